// Verification on rendered geometry with known answers.
#include <gtest/gtest.h>

#include "core/laser/laser_frame.h"
#include "core/params/param_table.h"
#include "core/simlab/sim_capture.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace {

// The chair standing 2.5 m from an end wall with one item on it, no noise.
Verification VerifyFacing(const sim::Doorway* door, const sim::Trap* trap) {
  sim::Scene s;
  s.name = "facing";
  s.camera.noise_sigma = 0;
  s.camera.motion_blur = false;
  s.path.wobble_pitch_deg = s.path.wobble_roll_deg = 0;
  s.corridor.width = 4;
  s.corridor.length = 3.5;
  s.path.start = 1.0;
  s.path.end = 1.5;
  if (door) s.doors.push_back(*door);
  if (trap) s.traps.push_back(*trap);
  SimSource source(s, {});
  sim::FrameTruth truth;
  const cv::Mat off = source.RenderFrame(0, false, &truth);
  const cv::Mat on = source.RenderFrame(0, true, nullptr);
  const DetectorParams p = MakePreset(Preset::kDefault);
  const LaserFrame laser = AnalyseLaser(on, off, SimTrueModel(), p);
  const cv::Rect2d b = truth.objects.at(0).bbox;
  return VerifyOpening(laser.range, laser.walls, b.x, b.x + b.width, p.verify, SimTrueModel());
}

TEST(Verify, AClosedDoorFacingTheChairIsAnOpeningOfItsWidth) {
  sim::Doorway d;
  d.wall = sim::Wall::kEnd;
  d.at = -0.455;
  d.width = 0.91;
  const Verification v = VerifyFacing(&d, nullptr);
  EXPECT_TRUE(v.verified) << v.reason;
  EXPECT_NEAR(v.width_m, 0.91, 0.01);
  EXPECT_NEAR(v.distance_m, 2.5, 0.02);
  EXPECT_NEAR(v.bearing_deg, 0, 1);
  EXPECT_NEAR(v.behind_m, 0.10, 0.02);  // the leaf's set-back
}

TEST(Verify, AnOpenDoorShowsTheRoomBehind) {
  sim::Doorway d;
  d.wall = sim::Wall::kEnd;
  d.at = -0.535;
  d.width = 1.07;
  d.leaf = sim::LeafState::kOpen;
  const Verification v = VerifyFacing(&d, nullptr);
  ASSERT_TRUE(v.verified) << v.reason;
  EXPECT_NEAR(v.width_m, 1.07, 0.02);
  EXPECT_GT(v.behind_m, 0.5);
}

TEST(Verify, ADoorTooWideForTheConfiguredRangeIsRefused) {
  sim::Doorway d;
  d.wall = sim::Wall::kEnd;
  d.at = -0.815;
  d.width = 1.63;
  d.kind = sim::DoorKind::kDouble;
  const Verification v = VerifyFacing(&d, nullptr);
  EXPECT_FALSE(v.verified);
  EXPECT_NE(v.reason.find("outside 0.70 to 1.20 m"), std::string::npos) << v.reason;
}

}  // namespace
}  // namespace lintel
