// The chair, its pan/tilt unit with the laser on top and the camera 12 in above it, and the
// web camera's pinhole model with optional radial distortion.
#pragma once

#include <opencv2/core.hpp>
#include <optional>

#include "core/sim/scene.h"

namespace lintel::sim {

inline constexpr int kFrameWidth = 640;
inline constexpr int kFrameHeight = 480;

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels; pixel (0, 0)'s centre is at (0, 0)
  double k1 = 0, k2 = 0;                  // x_d = x (1 + k1 r^2 + k2 r^4), normalised coords
  int width = kFrameWidth, height = kFrameHeight;
};
// 640x480 with the scene's horizontal field of view: fx = 320 / tan(hfov / 2), square pixels.
Intrinsics MakeIntrinsics(const CameraModel& camera);

// Where the pan/tilt unit points and whether the laser is on. Pan is positive to the left,
// tilt positive up, both relative to the chair (degrees).
struct RigState {
  double pan_deg = 0, tilt_deg = 0;
  bool laser_on = false;
};

struct ChairPose {
  double time_s = 0;
  double x = 0, z = 0;                 // on the floor (m)
  double yaw_deg = 0;                  // heading, positive turns left; 0 = along +z
  double pitch_deg = 0, roll_deg = 0;  // wobble
  double speed = 0;                    // m/s
};
// The chair `time_s` seconds into the scene's path at `speed` m/s (the scene's when <= 0).
ChairPose ChairAt(const Scene& scene, double time_s, double speed = 0);

// Camera and laser in the world. `R` has the camera's right, down and forward axes as
// columns (OpenCV convention), so a world point p is at R^T (p - centre) in camera frame.
struct CameraPose {
  cv::Vec3d centre;
  cv::Matx33d R;
  cv::Vec3d laser_origin;              // on the pan/tilt unit, camera_above_laser below the camera
  cv::Vec3d laser_normal;              // the laser sheet is the unit's horizontal plane
  cv::Vec3d unit_forward, unit_right;  // axes of the laser plane
};
CameraPose MakeCameraPose(const Rig& rig, const ChairPose& chair, const RigState& state);

// World point -> pixel (with distortion). nullopt behind the camera (depth < 1 cm).
std::optional<cv::Point2d> Project(const Intrinsics& k, const CameraPose& pose, const cv::Vec3d& p);
cv::Vec3d ToCamera(const CameraPose& pose, const cv::Vec3d& p);
cv::Point2d Distort(const Intrinsics& k, const cv::Point2d& undistorted_px);
cv::Point2d Undistort(const Intrinsics& k, const cv::Point2d& distorted_px);  // iterative

}  // namespace lintel::sim
