// Doorway verification from the laser's range profile: the columns' stripe rows become points
// in the laser plane, split-and-merge cuts them into straight segments, and a candidate is a
// doorway only if a wall line runs on both sides of it, the two sides are collinear, the gap
// between them is door-wide, and what lies in the gap is behind the wall (an open door's far
// return or a closed leaf set back in its frame), not in front of it (a cabinet) and not
// flush with it (a painted door, a bulletin board).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/laser/laser_model.h"
#include "core/laser/stripe.h"
#include "core/params/params.h"

namespace lintel {

struct RangePoint {
  int column = 0;
  double x = 0, z = 0;  // m in the laser plane: lateral (+ right) and forward
  double sigma = 0;     // m, range uncertainty from the row's sub-pixel error
};

struct RangeProfile {
  std::vector<RangePoint> points;  // ordered by column; columns without a return are absent
  std::vector<int> column_status;  // StripeStatus per column (as int), for display
  int width = 0;
};

RangeProfile ToRange(const StripeProfile& stripe, const LaserModel& model,
                     double row_sigma_px = 0.3);

struct WallSegment {
  int first = 0, last = 0;     // indices into RangeProfile::points
  double a = 0, b = 0, c = 0;  // line a x + b z + c = 0, (a, b) unit, oriented towards the camera
  cv::Point2d p0, p1;          // end points (m)
  double Length() const { return cv::norm(p1 - p0); }
};

// Split-and-merge over the ordered points; a jump between neighbours also splits.
std::vector<WallSegment> SplitAndMerge(const RangeProfile& range, double tolerance_m,
                                       double jump_m = 0.15);

// Why a candidate was or was not verified, as a value (the reason's text says it to a person).
enum class VerifyOutcome {
  kVerified,      // an opening in the plane of a wall
  kFlushThrough,  // the wall runs straight through it (painted door, stripe, board)
  kNoWall,        // no wall on one side or both (a door on display, open space, glass)
  kNotOneWall,    // the two sides are not one wall (angle or offset)
  kTooFar,        // beyond verify.max_range
  kWidth,         // the opening's width is outside verify.min_width..max_width
  kFewReturns,    // too few laser returns inside the opening (glass, reflection)
  kInFront,       // a surface stands in front of the wall (furniture such as a cabinet)
  kFlush,         // the leaf is flush with the wall (no opening)
};
const char* OutcomeName(VerifyOutcome outcome);  // "verified", "no wall", "not one wall", ...

struct Verification {
  bool verified = false;
  VerifyOutcome outcome = VerifyOutcome::kNoWall;
  std::string reason;  // why, for a person (also when verified: "opening 0.91 m, leaf ...")
  double width_m = 0, distance_m = 0, bearing_deg = 0;
  double behind_m = 0;  // median depth of the opening's returns behind the wall line
  // Between the two sides' wall lines, degrees (0: one wall; near 180: facing walls, the
  // candidate spans a corridor). Set when both sides had a wall.
  double walls_angle_deg = 0;
};

// Verifies the candidate seen between frame columns [u0, u1].
// `model` maps columns to rays (to place the jambs between columns).
Verification VerifyOpening(const RangeProfile& range, const std::vector<WallSegment>& walls,
                           double u0, double u1, const VerifyParams& params,
                           const LaserModel& model);

}  // namespace lintel
