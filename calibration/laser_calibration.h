// Calibrating the laser range finder from samples (tape-measured distance to a flat target,
// the stripe's row there): fy, cy and the laser pitch theta are fitted with Ceres (residuals in
// pixels, Huber loss, bounds), the baseline stays as measured. The covariance comes from
// ceres::Covariance scaled by the residual variance 2 * final_cost / (N - 3). A calibration
// is accepted only when it passes the gates below; otherwise the report says which gate
// failed and which distance would help most.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/laser/laser_model.h"

namespace lintel::calibration {

using Sample = LaserCalibration::Sample;

struct Options {
  LaserModel initial;  // fx and cx are kept; fy, cy, theta start here; baseline is fixed
  // Gates.
  int min_samples = 6;
  double min_span_m = 1.5;  // farthest minus nearest distance
  double max_rms_px = 0.5;
  double max_rel_sigma_fy = 0.05;  // relative
  double max_sigma_cy_px = 3.0;
  double max_sigma_theta_deg = 0.3;
  // Called after each solver iteration with its number; return false to cancel.
  std::function<bool(int)> progress;
};

struct Gate {
  std::string name;
  bool passed = false;
  std::string detail;
};

struct Report {
  bool solved = false;    // the solver ran to convergence (not cancelled, enough samples)
  bool accepted = false;  // solved and every gate passed
  bool cancelled = false;
  LaserCalibration calibration;  // the fit (also when not accepted), with its samples
  std::vector<double> residual_px, residual_mm;  // per sample (measured - model)
  std::vector<double> loo_error_mm;              // leave-one-out: distance error of each sample
  std::vector<Gate> gates;
  std::string hint;  // the distance to sample next
  int iterations = 0;
  std::string Text() const;  // a readable report
};

// Why a sample cannot be used (0 m or 100 m, no stripe, a duplicate), or nullopt.
std::optional<std::string> SampleProblem(const Sample& s, const std::vector<Sample>& existing);

Report Calibrate(const std::vector<Sample>& samples, const Options& options);

// Predicted range uncertainty (m) of a measurement at distance z: the model's (from the
// covariance) and the row's own noise (row_sigma_px, e.g. the fit's RMS) combined.
double MeasurementSigma(const LaserCalibration& c, double z, double row_sigma_px);

}  // namespace lintel::calibration
