#include "core/loop/pair_measure.h"

#include <algorithm>

#include "core/laser/align.h"

namespace lintel::loop {

PairMeasurement::PairMeasurement(const cv::Mat& on, const cv::Mat& off, const LaserModel& model,
                                 const DetectorParams& params)
    : on_(on),
      off_(off),
      model_(model),
      params_(params),
      as_taken_(AnalyseLaser(on, off, model, params)) {}

BoxMeasurement PairMeasurement::MeasureOne(const cv::Rect2f& box) {
  BoxMeasurement m{VerifyOpening(as_taken_.range, as_taken_.walls, box.x, box.x + box.width,
                                 params_.verify, model_),
                   box, false};
  if (m.verification.verified || !params_.loop.align_pair) return m;
  // Each pair is a measurement of the same scene; the candidate is a doorway if either shows
  // one. (A trap fails on geometry, flush or proud or without a wall, which neither
  // measurement can fake; tests/loop checks that none is announced.)
  if (!align_tried_) {
    align_tried_ = true;
    bool ok = false;
    const cv::Mat warped = AlignPair(on_, off_, &ok);
    if (ok) warped_ = AnalyseLaser(on_, warped, model_, params_);
  }
  if (!warped_) return m;
  Verification w = VerifyOpening(warped_->range, warped_->walls, box.x, box.x + box.width,
                                 params_.verify, model_);
  if (w.verified) m = {w, box, true};
  return m;
}

BoxMeasurement PairMeasurement::Measure(const cv::Rect2f& box,
                                        const std::vector<cv::Rect2f>& others) {
  BoxMeasurement m = MeasureOne(box);
  for (const cv::Rect2f& other : others) {
    if (m.verification.verified) break;
    const float overlap =
        (other & box).area() / std::max(1e-3f, std::min(other.area(), box.area()));
    if (other == box || overlap < 0.5f) continue;
    BoxMeasurement n = MeasureOne(other);
    if (n.verification.verified) m = n;
  }
  return m;
}

}  // namespace lintel::loop
