// Stage 1: camera frame to the grey half-resolution working image.
#pragma once

#include <opencv2/core.hpp>

namespace lintel {

// BGR (or grey) 8-bit frame -> grey, then pyrDown (5x5 Gaussian, half size), as the thesis does.
cv::Mat Preprocess(const cv::Mat& frame);

// A dark working image brightened: scaled so that its mean grey level is target_mean, by at
// most max_gain, and never darkened (target_mean 0: unchanged). The edge thresholds are in
// grey levels, so an underexposed frame (a dim corridor, an exposure locked for the laser)
// would lose its doorways' edges to them. Returns a new image; the input is not touched.
cv::Mat Brighten(const cv::Mat& working, double target_mean, double max_gain);

}  // namespace lintel
