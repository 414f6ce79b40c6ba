// The synthetic world for calibrating the laser: the chair standing still, square to a flat,
// plain wall `distance_m` ahead of the laser (the end wall of a wide, short corridor), for as
// long as the capture takes. The same scene serves the sim camera and the simulated
// controller's sonars, so the front sonar sees the same wall.
#pragma once

#include "core/sim/scene.h"

namespace lintel::sim {

// The spec that names it as a source ("sim:calibration"): the distance is the typed one.
inline constexpr const char* kCalibrationSourceSpec = "sim:calibration";

Scene CalibrationTargetScene(double distance_m, unsigned seed = 1);

}  // namespace lintel::sim
