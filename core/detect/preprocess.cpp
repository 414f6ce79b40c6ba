// Stage 1: greyscale and Gaussian pyramid step down.
#include "core/detect/preprocess.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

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

cv::Mat Brighten(const cv::Mat& working, double target_mean, double max_gain) {
  if (target_mean <= 0 || working.empty()) return working;
  const double gain = std::min(max_gain, target_mean / std::max(1.0, cv::mean(working)[0]));
  if (gain <= 1) return working;
  cv::Mat out;
  working.convertTo(out, CV_8U, gain);  // saturating
  return out;
}

}  // namespace lintel
