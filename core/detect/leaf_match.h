// Doorway leaves between jamb pairs: the cue that finds the doors of a real corridor, where
// side doors are seen at a grazing angle (tall and narrow, the near jamb taller than the far
// one, a lintel sloping towards the vanishing point or cut by the frame top) and no lintel
// edge need be found at all. A door leaf, or the dark room behind an open door, is darker
// than the wall on both sides of its frame; the corridor's bright far end, a painted stripe
// and the floor between two walls are not. Pure functions over the working image.
#pragma once

#include <opencv2/core.hpp>

#include "core/detect/types.h"
#include "core/params/params.h"

namespace lintel {

struct LeafOptions {       // working-image px where not said
  double min_height = 60;  // the shorter jamb's span over both
  double min_width = 4, max_width = 130;
  double min_aspect = 4.5, max_aspect = 14;  // height / width of the box (param table's defaults)
  double min_overlap = 0.6;                  // rows both jambs cover / the shorter jamb's rows
  double min_jamb_ratio = 0.4;  // shorter / longer jamb (perspective makes them unequal)
  double min_contrast = 0.3;    // (wall - leaf) / wall, from the mean grey levels
  double wall_strip = 0.5;      // width of the wall strip sampled beside each jamb, x the width
  double nms_iou = 0.1;
  // A doorway stands on the floor and is taller than a camera at walking or chair height, so
  // it spans the horizon: its top above and its bottom below the horizon row by this much
  // (working px). The horizon is the middle row for a level camera; < 0: no such test.
  double horizon_row = -1;
  double horizon_margin = 0;
};

// The leaf stage's options from the parameter table (lengths scaled to a working image of
// `rows`), the horizon at its middle row when leaf.spans_horizon (the pipeline moves it to the
// vanishing point's with leaf.horizon_from_vp).
LeafOptions LeafOptionsFor(const DetectorParams& p, int rows);

// Mean grey levels of a candidate's leaf (between its jambs, inset) and of the wall strips
// just outside each jamb, over the rows both jambs cover; a strip cut by the image edge is
// measured on what is inside when at least a quarter of it is, else it is < 0.
struct LeafLevels {
  double leaf = 0, left_wall = -1, right_wall = -1;
  // (wall - leaf) / wall with the brighter wall that is in the image; -1 when neither is.
  double Contrast() const;
  // Not brighter than the darker wall in the image either (a dark strip beside a darker picture
  // or casing is not a leaf). True when no wall is in the image.
  bool NoBrighterThanEitherWall() const;
};

// `integral` is cv::integral of the working image as CV_64F (one row and column more).
LeafLevels MeasureLeaf(const cv::Mat& integral, const Segment& left_jamb, const Segment& right_jamb,
                       double wall_strip);

// The leaf cue's gates, in the order FindLeaves applies them; a pair is a leaf when it passes
// them all.
enum class LeafGate {
  kPasses,
  kMinWidth,
  kMaxWidth,   // jamb to jamb
  kMinHeight,  // the shorter jamb
  kOverlap,
  kJambRatio,  // rows both cover; shorter / longer
  kHorizon,    // both must cross the horizon row
  kMinAspect,
  kMaxAspect,  // the box's height / width
  kContrast,
  kBrighter,  // the leaf against the walls beside it
};
const char* ToString(LeafGate gate);  // "passes", "min_height", ... (the parameters' names)

// The first gate the pair (`left`'s middle left of `right`'s, a = bottom or either way) fails,
// and when it passes all, the leaf candidate in *out (score its contrast). What FindLeaves
// does with each pair, for tools that ask why a door was not taken.
LeafGate JudgeLeaf(const cv::Mat& integral, const Segment& left, const Segment& right,
                   const LeafOptions& options, DoorCandidate* out = nullptr);

// Candidates from every pair of jambs (a = bottom, b = top) whose leaf is darker than the wall
// by min_contrast (and no brighter than the wall on its other side), with bbox set and the lintel
// the line between the jamb tops; overlapping candidates keep the higher contrast. Best (highest
// contrast) first. `integral` as for MeasureLeaf: computed once per frame by the caller, which
// measures other candidates against it too.
DoorCandidates FindLeaves(const cv::Mat& integral, const Segments& jambs,
                          const LeafOptions& options);

}  // namespace lintel
