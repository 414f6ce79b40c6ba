// One laser measurement: the stripe of a laser-on/laser-off pair, its range profile and the
// wall segments in it, and the verification of candidates against it.
#pragma once

#include "core/laser/laser_model.h"
#include "core/laser/stripe.h"
#include "core/laser/target_row.h"
#include "core/laser/verify.h"
#include "core/params/params.h"

namespace lintel {

struct LaserFrame {
  StripeProfile stripe;
  RangeProfile range;
  std::vector<WallSegment> walls;
};

LaserFrame AnalyseLaser(const cv::Mat& on, const cv::Mat& off, const LaserModel& model,
                        const DetectorParams& params);

}  // namespace lintel
