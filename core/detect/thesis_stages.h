// The thesis's segment stages (seed Appendix A), ported faithfully for the `thesis` preset:
// HoughLinesP, the VERT_ENOUGH / HORZ_ENOUGH filters, both merges and matchEm.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/detect/types.h"
#include "core/params/params.h"

namespace lintel {

using HoughLines = std::vector<cv::Vec4i>;

// Probabilistic Hough over all angles: rho 1 px, theta 1 degree. Lengths are already scaled.
HoughLines HoughSegments(const cv::Mat& edges, int min_votes, double min_length, double max_gap);

struct VerticalStage {
  Segments raw;         // after the verticality filter, bottom end first
  Segments merged;      // after the merge and the "top too low" filter
  int lowest_top = -1;  // row bounding the horizontal search (-1: none)
};

// detectVerticalLines + mergeVerticalLines. `max_drift`, `hgap`, `vgap`, `max_top_row` are in
// working pixels. With `lowest_top_bug` lowestTop is read through the stale pointer as the
// thesis did; otherwise it is the lowest (largest-row) top among the kept jambs.
VerticalStage ThesisVerticals(const HoughLines& lines, int max_drift, int hgap, int vgap,
                              int max_top_row, bool lowest_top_bug);

// detectHorizontalLines' slope filter and end ordering (left end first).
Segments ThesisHorizontalFilter(const HoughLines& lines, double max_slope);

// mergeHorizontalLines, including its improper joins (thesis Fig. 4.12).
Segments ThesisHorizontalMerge(const Segments& raw, int hgap, int vgap);

// matchEm: a lintel whose ends lie within `corner_distance` of two jamb tops more than
// `min_separation` apart; the first left jamb that fits is the only one tried.
DoorCandidates ThesisMatch(const Segments& verticals, const Segments& horizontals,
                           double corner_distance, double min_separation);

}  // namespace lintel
