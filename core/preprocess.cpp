// Stage 1: greyscale and Gaussian pyramid step down.
#include "core/preprocess.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace lintel {

cv::Mat Preprocess(const cv::Mat& frame) {
  if (frame.empty() || frame.depth() != CV_8U || (frame.channels() != 3 && frame.channels() != 1)) {
    throw Error("Preprocess: expected a non-empty 8-bit BGR or grey image");
  }
  cv::Mat grey;
  if (frame.channels() == 3) {
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = frame;
  }
  cv::Mat half;
  cv::pyrDown(grey, half);
  return half;
}

}  // namespace lintel
