// Edge images for jambs (vertical edges) and lintels (horizontal edges).
#include "core/edges.h"

#include <opencv2/imgproc.hpp>

#include <cstdlib>

namespace lintel {
namespace {

// |g| / 4 saturated to 8 bit: a 3x3 Sobel of an 8-bit image peaks at 4 * 255.
inline uint8_t Strength(int g) {
  const int v = std::abs(g) >> 2;
  return static_cast<uint8_t>(v > 255 ? 255 : v);
}

}  // namespace

Gradients ComputeGradients(const cv::Mat& grey) {
  Gradients g;
  cv::Sobel(grey, g.dx, CV_16S, 1, 0, 3);
  cv::Sobel(grey, g.dy, CV_16S, 0, 1, 3);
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
  const int rows = grey.rows, cols = grey.cols;
  out = cv::Mat::zeros(rows, cols, CV_8U);
  const int threshold = p.edge_threshold;
  for (int y = 0; y < rows; ++y) {
    const int16_t* dx = gradients->dx.ptr<int16_t>(y);
    const int16_t* dy = gradients->dy.ptr<int16_t>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 1; x + 1 < cols; ++x) {
      const int a = std::abs(dx[x]);
      if ((a >> 2) <= threshold || a < std::abs(dy[x])) continue;
      if (a >= std::abs(dx[x - 1]) && a > std::abs(dx[x + 1])) o[x] = Strength(a);
    }
  }
  return out;
}

cv::Mat HorizontalEdges(const cv::Mat& grey, const Gradients* gradients,
                        const HorizontalParams& p) {
  cv::Mat out;
  if (p.edge_op == HorizontalEdgeOp::kSobelYY || gradients == nullptr) {
    cv::Sobel(grey, out, CV_8U, 0, 2, 3);  // saturating 8-bit, as cvSobel in place did
    cv::threshold(out, out, p.edge_threshold, 255, cv::THRESH_TOZERO);
    return out;
  }
  const int rows = grey.rows, cols = grey.cols;
  out = cv::Mat::zeros(rows, cols, CV_8U);
  const int threshold = p.edge_threshold;
  for (int y = 1; y + 1 < rows; ++y) {
    const int16_t* up = gradients->dy.ptr<int16_t>(y - 1);
    const int16_t* dy = gradients->dy.ptr<int16_t>(y);
    const int16_t* down = gradients->dy.ptr<int16_t>(y + 1);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < cols; ++x) {
      const int a = std::abs(dy[x]);
      if ((a >> 2) <= threshold) continue;
      if (a >= std::abs(up[x]) && a > std::abs(down[x])) o[x] = Strength(a);
    }
  }
  return out;
}

}  // namespace lintel
