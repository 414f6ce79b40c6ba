// One laser flash, measured: the laser-on frame against its laser-off pair, for as many
// candidates as are in view (the line crosses the whole image). Lazily, also with the off
// frame warped onto the on frame (the chair moved between them).
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/laser/laser_frame.h"
#include "core/laser/verify.h"
#include "core/params/params.h"

namespace lintel::loop {

struct BoxMeasurement {
  Verification verification;
  cv::Rect2f box;        // the box measured (the candidate's, or a neighbour over it)
  bool aligned = false;  // measured on the warped pair
};

class PairMeasurement {
 public:
  PairMeasurement(const cv::Mat& on, const cv::Mat& off, const LaserModel& model,
                  const DetectorParams& params);

  // The box, then any other candidate of the off frame covering at least half of it, or half
  // of which it covers: the detector may follow half a doorway (an elevator's two leaves meet
  // in a seam) while another candidate spans all of it. The first box that measures an
  // opening in a wall wins; else the box's own refusal.
  BoxMeasurement Measure(const cv::Rect2f& box, const std::vector<cv::Rect2f>& others);
  const LaserFrame& laser(bool aligned) const { return aligned && warped_ ? *warped_ : as_taken_; }

 private:
  BoxMeasurement MeasureOne(const cv::Rect2f& box);

  const cv::Mat on_, off_;
  const LaserModel model_;
  const DetectorParams& params_;
  LaserFrame as_taken_;
  bool align_tried_ = false;
  std::optional<LaserFrame> warped_;
};

}  // namespace lintel::loop
