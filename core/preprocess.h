// Stage 1: camera frame to the grey half-resolution working image.
#pragma once

#include <opencv2/core.hpp>

namespace lintel {

// BGR (or grey) 8-bit frame -> grey, then pyrDown (5x5 Gaussian, half size), as the thesis does.
cv::Mat Preprocess(const cv::Mat& frame);

}  // namespace lintel
