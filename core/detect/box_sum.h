// Sums over axis-aligned boxes of an integral image (cv::integral, CV_64F: one row and column
// more than the image): what the leaf cue and the trained scorer's measurements read their
// grey levels and edge strengths from, a constant-time lookup per box. Inline: called for every
// candidate of every frame.
#pragma once

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

namespace lintel {

struct BoxSum {
  double sum = 0, area = 0;  // area in pixels; 0 when nothing of the box is in the image
  double Mean() const { return area > 0 ? sum / area : 0; }
  double MeanOr(double empty) const { return area > 0 ? sum / area : empty; }
};

// Over [x0, x1) x [y0, y1), corners rounded to the nearest pixel and clipped to the image.
inline BoxSum SumOver(const cv::Mat& integral, double x0, double y0, double x1, double y1) {
  const int cols = integral.cols - 1, rows = integral.rows - 1;
  const int a = std::clamp(int(std::lround(x0)), 0, cols),
            b = std::clamp(int(std::lround(x1)), 0, cols);
  const int c = std::clamp(int(std::lround(y0)), 0, rows),
            d = std::clamp(int(std::lround(y1)), 0, rows);
  if (b <= a || d <= c) return {};
  const double s = integral.at<double>(d, b) - integral.at<double>(c, b) -
                   integral.at<double>(d, a) + integral.at<double>(c, a);
  return {s, double((b - a) * (d - c))};
}

}  // namespace lintel
