// Restricted-angle segment extraction: trace one-pixel edge chains along the expected
// direction, split them where they bend, and fit a line to each straight piece. Replaces the
// all-angle HoughLinesP the thesis wished it could limit to near-vertical lines.
#pragma once

#include <opencv2/core.hpp>

#include "core/detect/types.h"

namespace lintel {

struct ChainOptions {
  double min_length = 36;     // working px, measured along the main axis
  int max_gap = 4;            // working px of missing edge bridged
  double max_tilt_deg = 6;    // vertical: largest tilt from vertical, degrees
  double max_slope = 2.0;     // horizontal: |dy/dx| allowed
  double straightness = 1.5;  // largest distance of a chain point from its fitted line, px
  int row_limit = -1;         // horizontal: only rows [0, row_limit) are searched (-1: all)
};

// Near-vertical segments from a thinned vertical-edge image; a = bottom end, b = top end.
Segments TraceVerticalSegments(const cv::Mat& edges, const ChainOptions& options);

// Segments of slope up to options.max_slope from a thinned horizontal-edge image; a = left end.
Segments TraceHorizontalSegments(const cv::Mat& edges, const ChainOptions& options);

}  // namespace lintel
