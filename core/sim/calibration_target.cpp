#include "core/sim/calibration_target.h"

namespace lintel::sim {

Scene CalibrationTargetScene(double distance_m, unsigned seed) {
  Scene s;
  s.name = "calibration";
  s.description = "a flat wall square to the chair, for calibrating the laser";
  s.seed = seed;
  s.corridor.width = 4.0;
  s.path.start = 1.0;
  // Arrives at once (1 um at 1 m/s) and stands: the distance stays exact.
  s.path.end = 1.0 + 1e-6;
  s.path.speed = 1.0;
  s.path.hold_s = 3600;
  s.corridor.length = s.path.end + distance_m;
  s.path.wobble_pitch_deg = s.path.wobble_roll_deg = 0;  // the chair stands still,
  s.path.sway_deg = 0;
  s.camera.motion_blur = false;  // so nothing smears
  return s;
}

}  // namespace lintel::sim
