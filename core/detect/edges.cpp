// Edge images for jambs (vertical edges) and lintels (horizontal edges).
#include "core/detect/edges.h"

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

namespace lintel {
namespace {

// 255 where `strength` exceeds `threshold` and is a local maximum along x (or along y):
// >= the previous neighbour and > the next. Vectorised through OpenCV's compare.
cv::Mat ThinAlong(const cv::Mat& strength, int threshold, bool along_x, int row_limit) {
  const int rows = row_limit < 0 ? strength.rows : std::min(row_limit, strength.rows);
  cv::Mat out = cv::Mat::zeros(strength.size(), CV_8U);
  if (rows < 3 || strength.cols < 3) return out;
  const cv::Mat s = strength.rowRange(0, rows);
  const cv::Rect mid =
      along_x ? cv::Rect(1, 0, s.cols - 2, rows) : cv::Rect(0, 1, s.cols, rows - 2);
  const cv::Rect prev =
      along_x ? cv::Rect(0, 0, s.cols - 2, rows) : cv::Rect(0, 0, s.cols, rows - 2);
  const cv::Rect next =
      along_x ? cv::Rect(2, 0, s.cols - 2, rows) : cv::Rect(0, 2, s.cols, rows - 2);
  cv::Mat ge, gt, strong;
  cv::compare(s(mid), s(prev), ge, cv::CMP_GE);
  cv::compare(s(mid), s(next), gt, cv::CMP_GT);
  cv::compare(s(mid), threshold, strong, cv::CMP_GT);
  cv::Mat m = out(mid);
  cv::bitwise_and(ge, gt, m);
  cv::bitwise_and(m, strong, m);
  return out;
}

}  // namespace

Gradients ComputeGradients(const cv::Mat& grey) {
  Gradients g;
  cv::Mat d;
  cv::Sobel(grey, d, CV_16S, 1, 0, 3);
  cv::convertScaleAbs(d, g.ax, 0.25);
  cv::Sobel(grey, d, CV_16S, 0, 1, 3);
  cv::convertScaleAbs(d, g.ay, 0.25);
  return g;
}

cv::Mat VerticalEdges(const cv::Mat& grey, const Gradients* gradients, const VerticalParams& p) {
  cv::Mat out;
  if (p.edge_op == VerticalEdgeOp::kLaplacian || gradients == nullptr) {
    cv::Mat lap;
    cv::Laplacian(grey, lap, CV_16S, 3);
    lap.convertTo(out, CV_8U);  // saturating, as cvConvertScale did
    cv::threshold(out, out, p.edge_threshold, 255, cv::THRESH_TOZERO);
    return out;
  }
  out = ThinAlong(gradients->ax, p.edge_threshold, /*along_x=*/true, -1);
  // Keep only edges that are more vertical than horizontal.
  cv::Mat vertical;
  cv::compare(gradients->ax, gradients->ay, vertical, cv::CMP_GE);
  cv::bitwise_and(out, vertical, out);
  cv::bitwise_and(out, gradients->ax, out, out);
  return out;
}

cv::Mat HorizontalEdges(const cv::Mat& grey, const Gradients* gradients, const HorizontalParams& p,
                        int row_limit) {
  cv::Mat out;
  if (p.edge_op == HorizontalEdgeOp::kSobelYY || gradients == nullptr) {
    cv::Sobel(grey, out, CV_8U, 0, 2, 3);  // saturating 8-bit, as cvSobel in place did
    cv::threshold(out, out, p.edge_threshold, 255, cv::THRESH_TOZERO);
    return out;
  }
  out = ThinAlong(gradients->ay, p.edge_threshold, /*along_x=*/false, row_limit);
  cv::bitwise_and(out, gradients->ay, out, out);
  return out;
}

}  // namespace lintel
