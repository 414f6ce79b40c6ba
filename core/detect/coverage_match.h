// Jamb-lintel matching for the `default` preset: every pair of jambs is tested for a lintel
// that covers the span between their tops, at any slope up to the perspective limit; one
// jamb may be the image border when a near door is cut by it. Overlapping candidates are
// reduced by non-maximum suppression on a geometric rank (lintel coverage and jamb support);
// the pipeline then scores the survivors from their evidence (candidate_score.h).
#pragma once

#include "core/detect/types.h"
#include "core/params/params.h"

namespace lintel {

struct CoverageOptions {
  double corner_distance = 13;  // working px: lintel line to jamb top, and end gaps
  double min_separation = 12;   // working px between jamb tops
  double min_coverage = 0.8;    // fraction of the span covered by lintel segments
  double max_slope = 2.0;       // |dy/dx| of the line between the tops
  double min_aspect = 1.5;      // height / width
  double max_aspect = 8.0;
  double min_jamb_ratio = 0.45;  // shorter jamb / longer jamb
  double min_height = 0;         // working px, lintel to the lower jamb end
  double nms_iou = 0.1;
  int image_cols = 0;  // working image width, for border jambs (0: no border jambs)
};

// The match stage's options from the parameter table, lengths scaled to a working image of
// `rows` x `cols` (border jambs only with match.border_jambs).
CoverageOptions CoverageOptionsFor(const DetectorParams& p, int rows, int cols);

// Candidates with bbox and score filled in, best first.
DoorCandidates MatchByCoverage(const Segments& verticals, const Segments& horizontals,
                               const CoverageOptions& options);

// Axis-aligned box of a candidate: from the highest of its top points to the lower bottom.
cv::Rect2f CandidateBox(const DoorCandidate& door);
float IoU(const cv::Rect2f& a, const cv::Rect2f& b);

// Keeps candidates (sorted by score, best first) that overlap no better one by > max_iou.
DoorCandidates SuppressOverlaps(DoorCandidates doors, double max_iou);

}  // namespace lintel
