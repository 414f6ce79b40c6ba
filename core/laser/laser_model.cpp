#include "core/laser/laser_model.h"

#include <cmath>

namespace lintel {

double LaserModel::Row(double z) const {
  return cy + fy * std::tan(std::atan(baseline / z) - theta);
}

std::optional<std::array<double, 2>> LaserModel::Point(double u, double v) const {
  const double a = std::atan((v - cy) / fy) + theta;  // angle below the sheet
  if (a <= 1e-6) return std::nullopt;
  const double z = baseline / std::tan(a);
  const double depth = baseline * std::sin(theta) + z * std::cos(theta);  // camera depth
  return std::array<double, 2>{(u - cx) * depth / fx, z};
}

double LaserModel::DepthPerRow(double v) const {
  const double t = (v - cy) / fy;
  const double a = std::atan(t) + theta;
  // Z = b / tan(a), da/dv = 1 / (fy (1 + t^2)).
  return -baseline / (std::sin(a) * std::sin(a)) / (fy * (1 + t * t));
}

double LaserCalibration::SigmaZ(double z) const {
  // Z(v) at the row this model predicts for z; dZ/dp = -(dv/dp) / (dv/dZ).
  const LaserModel& m = model;
  const double alpha = std::atan(m.baseline / z) - m.theta;
  const double sec2 = 1 / (std::cos(alpha) * std::cos(alpha));
  const double dv_dz = m.fy * sec2 * (-m.baseline / (z * z + m.baseline * m.baseline));
  const double dv[3] = {std::tan(alpha), 1.0, -m.fy * sec2};  // d v / d(fy, cy, theta)
  double var = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) var += dv[i] * covariance[size_t(i) * 3 + size_t(j)] * dv[j];
  return std::sqrt(std::max(0.0, var)) / std::abs(dv_dz);
}

}  // namespace lintel
