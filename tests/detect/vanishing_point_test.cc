// The vanishing point: exact on drawn lines, refused where there is no corridor, and where
// the synthetic camera's own yaw puts it on every frame of a swaying walk.
#include "core/detect/vanishing_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/detect/coverage_match.h"
#include "core/detect/pipeline.h"
#include "core/params/param_table.h"
#include "core/sources/sim_source.h"
#include "core/util/angles.h"

namespace lintel {
namespace {

// A segment of the line through `vp` at `slope` (dy/dx), from x0 to x1.
Segment Toward(cv::Point2f vp, float slope, float x0, float x1) {
  return {{x0, vp.y + slope * (x0 - vp.x)}, {x1, vp.y + slope * (x1 - vp.x)}};
}

TEST(VanishingPoint, FoundWhereTheCorridorsLinesMeet) {
  const cv::Point2f vp(171.5f, 118.25f);
  const Segments s = {Toward(vp, 0.6f, 10, 80),    Toward(vp, 0.35f, 40, 120),
                      Toward(vp, -0.5f, 230, 300), Toward(vp, -0.9f, 200, 250),
                      {{20, 200}, {300, 202}},  // a lintel seen square on: no vote
                      {{50, 30}, {90, 100}}};   // a stray
  const auto found = FindVanishingPoint(s, {320, 240});
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->point.x, vp.x, 0.05);
  EXPECT_NEAR(found->point.y, vp.y, 0.05);
  EXPECT_EQ(found->falling, 2);
  EXPECT_EQ(found->rising, 2);
}

TEST(VanishingPoint, NoneWithoutLinesOfBothSlopes) {
  const cv::Point2f vp(160, 120);
  // One wall only (a camera turned to it): every line falls towards the point.
  EXPECT_FALSE(FindVanishingPoint(
      {Toward(vp, 0.6f, 10, 80), Toward(vp, 0.3f, 20, 100), Toward(vp, 1.2f, 60, 120)},
      {320, 240}));
  // A door seen square on: its lintel and the floor line are flat.
  EXPECT_FALSE(FindVanishingPoint({{{100, 40}, {200, 41}}, {{90, 200}, {210, 198}}}, {320, 240}));
  // Two lines only: any two lines of opposite slope meet somewhere.
  EXPECT_FALSE(
      FindVanishingPoint({Toward(vp, 0.6f, 10, 80), Toward(vp, -0.6f, 240, 300)}, {320, 240}));
}

// On the proxy of the real walk (a camera swaying 8 deg left and right) the point is where
// the camera's yaw puts the corridor's direction: u = cx + fx tan(yaw), yaw + left.
TEST(VanishingPoint, FollowsTheSwayingCameraOfGlossyCorridor) {
  std::string error;
  auto sim = OpenSimSource("sim:glossy_corridor", {}, &error);
  ASSERT_TRUE(sim) << error;
  const DetectorParams params;
  int frames = 0, found = 0, near = 0;
  for (int i = 0; i < sim->FrameCount(); i += 5, ++frames) {
    sim::FrameTruth truth;
    const cv::Mat image = sim->RenderFrame(i, false, &truth);
    const FrameResult r = DetectDoorways(image, params);
    const auto vp = FindVanishingPoint(r.merged_horizontal, r.working.size());
    if (!vp) continue;
    ++found;
    const double expected = 319.5 + 554.256 * std::tan(DegToRad(truth.chair.yaw_deg));
    const double u = vp->point.x * r.working_to_frame;
    if (std::getenv("LINTEL_VP_TRACE"))
      std::printf("frame %d: vp %.1f,%.1f (expected column %.1f) support %.0f %d/%d\n", i, u,
                  vp->point.y * r.working_to_frame, expected, vp->support, vp->falling, vp->rising);
    if (std::abs(u - expected) < 10) ++near;
  }
  std::printf("vanishing point found on %d of %d frames, %d within 10 px of the truth\n", found,
              frames, near);
  EXPECT_GE(found, frames * 6 / 10);
  EXPECT_GE(near, found * 9 / 10);
}

// leaf.horizon_from_vp: with the camera pitched down 12 degrees the horizon is well above the
// middle row, and doors whose jambs end above the middle row are found as leaves only when the
// horizon is taken from the vanishing point. Level, the two rules agree closely.
TEST(VanishingPoint, GivesTheLeafCueItsHorizonWhenTheCameraIsPitched) {
  std::string error;
  auto sim = OpenSimSource("sim:corridor", {}, &error);
  ASSERT_TRUE(sim) << error;
  DetectorParams middle = MakePreset(Preset::kDefault);
  DetectorParams from_vp = middle;
  from_vp.leaf.horizon_from_vp = true;
  // Leaves on a real door of the frame (IoU >= 0.3 with a seen door's box).
  auto door_leaves = [](const FrameResult& r, const sim::FrameTruth& truth) {
    int n = 0;
    for (const DoorCandidate& d : r.doors) {
      if (d.cue != DoorCandidate::Cue::kLeaf) continue;
      const cv::Rect2f box(
          d.bbox.x * float(r.working_to_frame), d.bbox.y * float(r.working_to_frame),
          d.bbox.width * float(r.working_to_frame), d.bbox.height * float(r.working_to_frame));
      for (const sim::ObjectTruth& o : truth.objects)
        if (o.kind == sim::ObjectKind::kDoor && o.Seen() && IoU(box, o.bbox) >= 0.3) {
          ++n;
          break;
        }
    }
    return n;
  };
  int pitched_middle = 0, pitched_vp = 0, level_middle = 0, level_vp = 0;
  for (int i = 0; i < sim->FrameCount(); i += 12) {
    sim::FrameTruth truth;
    const cv::Mat down = sim->RenderFrame(i, false, 0, -12, &truth);
    pitched_middle += door_leaves(DetectDoorways(down, middle), truth);
    pitched_vp += door_leaves(DetectDoorways(down, from_vp), truth);
    const cv::Mat level = sim->RenderFrame(i, false, &truth);
    level_middle += door_leaves(DetectDoorways(level, middle), truth);
    level_vp += door_leaves(DetectDoorways(level, from_vp), truth);
  }
  std::printf(
      "door leaves, camera pitched down 12 deg: middle row %d, vanishing point %d; "
      "level: %d, %d\n",
      pitched_middle, pitched_vp, level_middle, level_vp);
  EXPECT_GT(pitched_vp, pitched_middle + pitched_middle / 4);
  EXPECT_NEAR(level_vp, level_middle, std::max(2, level_middle / 5));
}

}  // namespace
}  // namespace lintel
