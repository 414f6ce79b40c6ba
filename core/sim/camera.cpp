#include "core/sim/camera.h"

#include <cmath>

#include "core/util/angles.h"

namespace lintel::sim {
namespace {

// Rotation by `angle` (rad) about unit `axis` (Rodrigues).
cv::Matx33d Rotation(const cv::Vec3d& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return cv::Matx33d(t * a[0] * a[0] + c, t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1],
                     t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c, t * a[1] * a[2] - s * a[0],
                     t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c);
}

}  // namespace

Intrinsics MakeIntrinsics(const CameraModel& camera) {
  Intrinsics k;
  k.fx = k.fy = (kFrameWidth / 2.0) / std::tan(DegToRad(camera.hfov_deg) / 2);
  k.cx = (kFrameWidth - 1) / 2.0;
  k.cy = (kFrameHeight - 1) / 2.0;
  k.k1 = camera.k1;
  k.k2 = camera.k2;
  return k;
}

ChairPose ChairAt(const Scene& scene, double time_s, double speed) {
  const Path& p = scene.path;
  ChairPose c;
  c.time_s = time_s;
  c.speed = speed > 0 ? speed : p.speed;
  c.x = p.x;
  c.z = std::min(p.end, p.start + c.speed * time_s);
  // Wobble: two incommensurate sinusoids per axis, phases fixed by the scene's seed.
  const double ph = (scene.seed % 997) * 0.7;
  const double w = 2 * kPi * p.wobble_hz * time_s;
  c.pitch_deg = p.wobble_pitch_deg * (0.7 * std::sin(w + ph) + 0.3 * std::sin(2.71 * w + 2 * ph));
  c.roll_deg =
      p.wobble_roll_deg * (0.6 * std::sin(1.37 * w + 3 * ph) + 0.4 * std::sin(3.1 * w + ph));
  // Looking left and right, not quite periodically (a person, not a metronome).
  const double sw = 2 * kPi * p.sway_hz * time_s;
  c.yaw_deg = p.sway_deg * (0.8 * std::sin(sw + ph) + 0.2 * std::sin(2.3 * sw + 2 * ph));
  return c;
}

CameraPose MakeCameraPose(const Rig& rig, const ChairPose& chair, const RigState& state) {
  // Unit axes start as world right (x), up (y), forward (z); each rotation turns all three.
  cv::Vec3d right(1, 0, 0), up(0, 1, 0), forward(0, 0, 1);
  auto turn = [&](const cv::Vec3d& axis, double deg) {
    const cv::Matx33d r = Rotation(cv::normalize(axis), DegToRad(deg));
    right = r * right;
    up = r * up;
    forward = r * forward;
  };
  // A positive right-handed turn about +y swings forward toward +x (right), and one about
  // +x pitches the nose down; the conventions here are left-positive and up-positive.
  turn(up, -chair.yaw_deg);
  turn(right, -chair.pitch_deg);
  turn(forward, chair.roll_deg);
  turn(up, -state.pan_deg);      // pan about the unit's vertical axis
  turn(right, -state.tilt_deg);  // tilt
  CameraPose pose;
  pose.laser_origin = cv::Vec3d(chair.x, rig.laser_height, chair.z);
  pose.laser_normal = up;
  pose.unit_forward = forward;
  pose.unit_right = right;
  pose.centre = pose.laser_origin + up * rig.camera_above_laser;
  // The camera is pitched down by laser_pitch_deg relative to the laser sheet.
  const cv::Matx33d mount = Rotation(right, DegToRad(rig.laser_pitch_deg));
  const cv::Vec3d cam_forward = mount * forward, cam_down = mount * (-up);
  pose.R = cv::Matx33d(right[0], cam_down[0], cam_forward[0], right[1], cam_down[1], cam_forward[1],
                       right[2], cam_down[2], cam_forward[2]);
  return pose;
}

cv::Vec3d ToCamera(const CameraPose& pose, const cv::Vec3d& p) {
  return pose.R.t() * (p - pose.centre);
}

cv::Point2d Distort(const Intrinsics& k, const cv::Point2d& u) {
  if (k.k1 == 0 && k.k2 == 0) return u;
  const double x = (u.x - k.cx) / k.fx, y = (u.y - k.cy) / k.fy;
  const double r2 = x * x + y * y, s = 1 + k.k1 * r2 + k.k2 * r2 * r2;
  return {k.cx + k.fx * x * s, k.cy + k.fy * y * s};
}

cv::Point2d Undistort(const Intrinsics& k, const cv::Point2d& d) {
  if (k.k1 == 0 && k.k2 == 0) return d;
  const double xd = (d.x - k.cx) / k.fx, yd = (d.y - k.cy) / k.fy;
  double x = xd, y = yd;
  for (int i = 0; i < 20; ++i) {
    const double r2 = x * x + y * y, s = 1 + k.k1 * r2 + k.k2 * r2 * r2;
    x = xd / s;
    y = yd / s;
  }
  return {k.cx + k.fx * x, k.cy + k.fy * y};
}

std::optional<cv::Point2d> Project(const Intrinsics& k, const CameraPose& pose,
                                   const cv::Vec3d& p) {
  const cv::Vec3d c = ToCamera(pose, p);
  if (c[2] < 0.01) return std::nullopt;
  return Distort(k, {k.cx + k.fx * c[0] / c[2], k.cy + k.fy * c[1] / c[2]});
}

}  // namespace lintel::sim
