// The laser range finder's geometry: the laser sheet lies `baseline` below the camera centre
// (measured, not fitted), the camera is pitched `theta` down from the sheet, and a point of
// the sheet at forward distance Z (lateral X) is seen at
//   v = cy + fy tan(atan(baseline / Z) - theta),   u = cx + fx X / (baseline sin theta + Z cos
//   theta).
// This is exact for a pinhole camera; the small-angle form D = h / tan(pfc rpc + ro) is not.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lintel {

struct LaserModel {
  double fx = 554.256, fy = 554.256;  // px
  double cx = 319.5, cy = 239.5;      // px
  double theta = 0.0;                 // rad, camera pitched down from the sheet
  double baseline = 0.305;            // m (12 in)

  double Row(double z) const;  // stripe row of a surface Z metres ahead
  // Forward and lateral distance (m) of the sheet point seen at (u, v); nullopt when the row
  // is above the horizon of the sheet (no intersection in front).
  std::optional<std::array<double, 2>> Point(double u, double v) const;
  // dZ/dv (m per px) at row v, for turning a row's uncertainty into a range's.
  double DepthPerRow(double v) const;
};

// A calibration as stored in the config: the model, its uncertainty and how it was made.
struct LaserCalibration {
  LaserModel model;
  std::array<double, 9> covariance{};  // of (fy, cy, theta), row-major; px, px, rad
  std::string date;                    // ISO 8601
  double rms_px = 0, loo_rms_mm = 0;
  struct Sample {
    double distance_m = 0;
    double row = 0;  // median stripe row over the target's columns
    int columns = 0;
  };
  std::vector<Sample> samples;
  // sigma of Z at `z` metres from the parameter covariance (m).
  double SigmaZ(double z) const;
};

}  // namespace lintel
