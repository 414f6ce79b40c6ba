#include "core/laser/laser_frame.h"

#include <algorithm>
#include <cmath>

#include "core/sim_source.h"

namespace lintel {

LaserFrame AnalyseLaser(const cv::Mat& on, const cv::Mat& off, const LaserModel& model,
                        const DetectorParams& params) {
  LaserFrame f;
  f.stripe = ExtractStripe(on, off, params.stripe);
  f.range = ToRange(f.stripe, model);
  f.walls = SplitAndMerge(f.range, params.verify.split_tolerance);
  return f;
}

LaserModel SimTrueModel() {
  const sim::Scene s;
  const sim::Intrinsics k = sim::MakeIntrinsics(s.camera);
  LaserModel m;
  m.fx = k.fx;
  m.fy = k.fy;
  m.cx = k.cx;
  m.cy = k.cy;
  m.theta = s.rig.laser_pitch_deg * 3.14159265358979323846 / 180;
  m.baseline = s.rig.camera_above_laser;
  return m;
}

std::optional<LaserCalibration::Sample> CaptureSimSample(double distance_m, unsigned seed,
                                                         const StripeParams& params,
                                                         std::string* error) {
  if (!(distance_m >= 0.3 && distance_m <= 10)) {
    *error = "the target must be 0.3 to 10 m away";
    return std::nullopt;
  }
  sim::Scene s;
  s.name = "calibration target";
  s.seed = seed;
  s.corridor.width = 4.0;
  s.corridor.length = 1.0 + distance_m;
  s.path.start = 1.0;
  s.path.end = 1.5;
  s.path.wobble_pitch_deg = s.path.wobble_roll_deg = 0;  // the chair stands still,
  s.camera.motion_blur = false;                          // so nothing smears
  SimSource source(s, {});
  const cv::Mat on = source.RenderFrame(0, true, nullptr);
  const cv::Mat off = source.RenderFrame(0, false, nullptr);
  const StripeProfile stripe = ExtractStripe(on, off, params);
  std::vector<float> rows;
  for (int x = 220; x <= 420; ++x)
    if (stripe.status[size_t(x)] == StripeStatus::kFound) rows.push_back(stripe.row[size_t(x)]);
  LaserCalibration::Sample sample;
  sample.distance_m = distance_m;
  sample.columns = int(rows.size());
  if (rows.size() < 20) {
    *error = "no laser stripe found on the target";
    sample.row = std::nan("");
    return sample;
  }
  std::nth_element(rows.begin(), rows.begin() + long(rows.size() / 2), rows.end());
  sample.row = rows[rows.size() / 2];
  return sample;
}

}  // namespace lintel
