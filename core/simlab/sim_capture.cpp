#include "core/simlab/sim_capture.h"

#include <cmath>
#include <numbers>

#include "core/sim/calibration_target.h"
#include "core/sources/sim_source.h"

namespace lintel {

LaserModel SimTrueModel() {
  const sim::Scene s;
  const sim::Intrinsics k = sim::MakeIntrinsics(s.camera);
  LaserModel m;
  m.fx = k.fx;
  m.fy = k.fy;
  m.cx = k.cx;
  m.cy = k.cy;
  m.theta = s.rig.laser_pitch_deg * std::numbers::pi / 180;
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
