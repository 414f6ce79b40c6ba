// Calibration from the synthetic world: a sample captured with the chair standing still in
// front of the synthetic target, and the synthetic camera's true model to compare a fit with.
// Here, above both the laser and the sources, so that the laser knows nothing of the world.
#pragma once

#include <optional>
#include <string>

#include "core/laser/laser_model.h"
#include "core/laser/stripe.h"
#include "core/laser/target_row.h"

namespace lintel {

// A calibration sample from the synthetic world: the chair standing still, facing a flat
// wall `distance_m` ahead of the laser. The row is the median stripe row over the central
// columns. `seed` varies the sensor noise between samples.
std::optional<LaserCalibration::Sample> CaptureSimSample(double distance_m, unsigned seed,
                                                         const StripeParams& params,
                                                         std::string* error);

// The distances (m) at which the synthetic calibration captures its samples: 0.8 to 4.2 m,
// closer together near the chair where the range changes fastest with the row.
inline constexpr double kSimCalibrationDistances[] = {0.8, 1.2, 1.6, 2.0, 2.5, 3.0, 3.6, 4.2};

// The central columns of the synthetic target (px): square to the camera, nothing else there.
inline constexpr ColumnSpan kSimTargetColumns{220, 420};

// The true model of the synthetic camera (for comparing a calibration with the truth).
LaserModel SimTrueModel();

}  // namespace lintel
