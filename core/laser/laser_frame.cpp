#include "core/laser/laser_frame.h"

#include <algorithm>
#include <cmath>

#include "core/laser/target_row.h"
#include "core/sim/calibration_target.h"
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
  SimSource source(sim::CalibrationTargetScene(distance_m, seed), {});
  const cv::Mat on = source.RenderFrame(0, true, nullptr);
  const cv::Mat off = source.RenderFrame(0, false, nullptr);
  const TargetRow row = MeasureTargetRow(ExtractStripe(on, off, params), kSimTargetColumns);
  LaserCalibration::Sample sample;
  sample.distance_m = distance_m;
  sample.columns = row.columns;
  sample.row = row.error.empty() ? row.row : std::nan("");
  if (!row.error.empty()) {
    *error = "no laser stripe found on the target";
    return sample;
  }
  return sample;
}

}  // namespace lintel
