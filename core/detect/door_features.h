// The trained scorer's side of the candidate search (after Chen and Birchfield: many weak
// cues, combined by boosting trained on labelled doors). Candidates come from every pair of
// jambs that could be a doorway's, loosely gated by shape; each is described by cheap
// measurements of its geometry, its edges and its grey levels against the wall beside it,
// read from integral images made once per frame. Pure functions over the working image.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "core/detect/types.h"

namespace lintel {

// The measurements, in the order the model file names them (door_model.h).
enum DoorFeature : int {
  kLogAspect,         // log(height / width)
  kHeightShare,       // box height / image height
  kWidthShare,        // box width / image width
  kTopRow,            // box top / image height
  kBottomRow,         // box bottom / image height
  kCentreColumn,      // |box centre - image centre| / image width
  kJambRatio,         // shorter jamb / longer jamb
  kJambOverlap,       // rows both jambs cover / the shorter jamb's rows
  kJambSupport,       // mean jamb length / box height
  kJambTilt,          // |tilt of left - tilt of right|, degrees
  kLeftJambEdge,      // vertical edge strength in a strip along the left jamb, / 255
  kRightJambEdge,     // ... right jamb
  kLintelEdge,        // horizontal edge strength along the box's top
  kFloorEdge,         // ... along its bottom
  kInsideVertical,    // vertical edge strength inside (inset), clutter of a cabinet or shelves
  kInsideHorizontal,  // horizontal edge strength inside
  kLeafLevel,         // mean grey inside / 255
  kLeafTexture,       // grey standard deviation inside / 255
  kLeftContrast,      // (left wall - leaf) / max(left wall, leaf); 0 when no wall is in view
  kRightContrast,     // ... right wall
  kWallDifference,    // |left wall - right wall| / 255
  kWallTexture,       // grey standard deviation of the wall strips / 255
  kAboveHorizon,    // share of the box above the horizon row (the vanishing point's, or the middle)
  kLintelCoverage,  // share of the top covered by horizontal segments along it
  kInsideJambs,     // vertical segments inside the box, / 4 (at most 1)
  kAtBorder,        // the box touches the left or right image border
  kDoorFeatureCount
};
using DoorFeatures = std::array<float, kDoorFeatureCount>;
const char* DoorFeatureName(int feature);  // "log_aspect", ... (the model file's names)

// What every candidate of one frame is measured against: integral images of the working grey
// image (and its square) and of both edge maps, and the horizon row.
struct FrameEvidence {
  cv::Mat grey, grey_sq, vertical, horizontal;  // cv::integral outputs (one row and column more)
  cv::Size size;                                // the working image's
  double horizon_row = 0;                       // working px
};
// `horizontal_edges` may be empty (no horizontal evidence). `horizon_row` < 0: the middle row.
FrameEvidence MakeEvidence(const cv::Mat& working, const cv::Mat& vertical_edges,
                           const cv::Mat& horizontal_edges, double horizon_row = -1);

struct PairOptions {       // working px where not said
  double min_height = 30;  // the box's
  double min_width = 4;
  double max_width_share = 0.9;              // of the image width
  double min_aspect = 0.8, max_aspect = 14;  // box height / width
  double min_overlap = 0.3;                  // rows both jambs cover / the shorter jamb's
  double min_jamb_ratio = 0.2;               // shorter / longer jamb
  size_t max_candidates = 400;               // the tallest pairs first when there are more
};

// Every jamb pair passing the gates, as candidates (cue kPair) with their boxes.
DoorCandidates PairCandidates(const Segments& verticals, cv::Size size, const PairOptions& o);

DoorFeatures MeasureFeatures(const DoorCandidate& door, const FrameEvidence& evidence,
                             const Segments& verticals, const Segments& horizontals);

// The trained scorer's candidates of one frame with their measurements, from the working
// image, the vertical edge map and both merged segment sets (the pipeline's); `horizontal_edges`
// over the whole frame; `horizon_row` < 0 for the middle row. `min_height` in working px.
struct MeasuredCandidates {
  DoorCandidates doors;
  std::vector<DoorFeatures> features;
};
MeasuredCandidates MeasureCandidates(const cv::Mat& working, const cv::Mat& vertical_edges,
                                     const cv::Mat& horizontal_edges, const Segments& verticals,
                                     const Segments& horizontals, double horizon_row,
                                     const PairOptions& options);

}  // namespace lintel
