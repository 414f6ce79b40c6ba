// Stages 2 and 5: vertical and horizontal edge images (8-bit, zero where no edge).
#pragma once

#include <opencv2/core.hpp>

#include "core/params/params.h"

namespace lintel {

// First-order gradient strengths of the working image, shared by both edge stages:
// |d/dx| / 4 and |d/dy| / 4 of a 3x3 Sobel, saturated to 8 bit (a step of s grey levels
// gives s).
struct Gradients {
  cv::Mat ax;
  cv::Mat ay;
};
Gradients ComputeGradients(const cv::Mat& grey);

// Laplacian: 3x3 aperture, saturated to 8 bit (negative responses become 0), threshold to zero.
// SobelX: |dx| / 4 where |dx| >= |dy|, thinned to one pixel by horizontal non-maximum
// suppression, threshold to zero. `gradients` is needed only for SobelX.
cv::Mat VerticalEdges(const cv::Mat& grey, const Gradients* gradients, const VerticalParams& p);

// SobelYY: 2nd-order y Sobel saturated to 8 bit, threshold to zero (the thesis).
// SobelY: |dy| / 4 thinned by vertical non-maximum suppression, threshold to zero, computed
// only in rows [0, row_limit) (the lintel search region; -1 = all rows).
cv::Mat HorizontalEdges(const cv::Mat& grey, const Gradients* gradients, const HorizontalParams& p,
                        int row_limit = -1);

}  // namespace lintel
