// The renderer against hand-computed geometry, the laser against triangulation, ground truth
// round trips, determinism and exact random access.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/sim/renderer.h"
#include "core/sim/scene_json.h"
#include "core/sim/world.h"
#include "core/sources/sim_source.h"
#include "core/util/angles.h"

namespace lintel::sim {
namespace {

const double kF = 320.0 / std::tan(DegToRad(30));  // 554.256 px at 60 degrees
const double kCx = 319.5, kCy = 239.5;

// A corridor with nothing moving or noisy, so pixels can be predicted by hand.
Scene QuietScene() {
  Scene s;
  s.name = "quiet";
  s.camera.noise_sigma = 0;
  s.camera.motion_blur = false;
  s.path.wobble_pitch_deg = s.path.wobble_roll_deg = 0;
  s.path.start = 0.5;
  s.rig.laser_pitch_deg = 0;
  return s;
}

cv::Mat Render(const Scene& scene, double time_s, bool laser, FrameTruth* truth) {
  Renderer renderer(BuildWorld(scene));
  RenderRequest req;
  req.chair = ChairAt(scene, time_s);
  req.rig.laser_on = laser;
  req.pose = MakeCameraPose(scene.rig, req.chair, req.rig);
  return renderer.Render(req, truth);
}

TEST(Renderer, DoorAtKnownDistanceProjectsToHandComputedPixels) {
  Scene s = QuietScene();
  Doorway d;
  d.wall = Wall::kLeft;
  d.at = 5.0;
  d.width = 0.9;
  d.trim_width = 0;  // so the wall's own corner is the visible edge
  s.doors.push_back(d);
  FrameTruth truth;
  const cv::Mat img = Render(s, 0.0, false, &truth);
  // Camera at (0, 0.8 + 0.305, 0.5), level; the near jamb is 4.5 m ahead and 1.1 m left.
  const double u_near = kCx - kF * 1.1 / 4.5;                // 184.015
  const double v_floor = kCy + kF * 1.105 / 4.5;             // 375.601
  const double u_far = kCx - kF * 1.1 / 5.4;                 // 206.596
  const double v_top_far = kCy - kF * (2.03 - 1.105) / 5.4;  // 144.560
  ASSERT_EQ(truth.objects.size(), 1u);
  const ObjectTruth& o = truth.objects[0];
  EXPECT_NEAR(o.left_bottom.x, u_near, 1.0);
  EXPECT_NEAR(o.left_bottom.y, v_floor, 1.0);
  EXPECT_NEAR(o.right_top.x, u_far, 1.0);
  EXPECT_NEAR(o.right_top.y, v_top_far, 1.0);
  // Distance and bearing are to the middle of the threshold, 4.95 m ahead.
  EXPECT_NEAR(o.distance_m, std::hypot(1.1, 4.95), 1e-6);
  EXPECT_NEAR(o.bearing_deg, RadToDeg(std::atan2(1.1, 4.95)), 1e-6);  // to the left: positive
  EXPECT_EQ(o.wall, "left");
  EXPECT_DOUBLE_EQ(o.visible_fraction, 1.0);
  // And the picture agrees: the wall-to-leaf edge on row 300 sits at the near jamb.
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  const double wall = grey.at<uchar>(300, 172), leaf = grey.at<uchar>(300, 196);
  ASSERT_GT(wall - leaf, 40) << "wall " << wall << " leaf " << leaf;
  double edge = -1;
  for (int x = 172; x < 196; ++x) {
    const double a = grey.at<uchar>(300, x), b = grey.at<uchar>(300, x + 1),
                 mid = (wall + leaf) / 2;
    if (a >= mid && b < mid) edge = x + (a - mid) / (a - b);
  }
  EXPECT_NEAR(edge, u_near, 1.0);
}

TEST(Renderer, APolishedFloorMirrorsTheDoorAndTheEndWallHasAWindow) {
  Scene s = QuietScene();
  Doorway d;
  d.wall = Wall::kLeft;
  d.at = 4.5;
  d.width = 0.9;
  d.leaf_colour = {60, 40, 30};
  s.doors.push_back(d);
  s.corridor.wall_colour = {236, 236, 232};
  const auto grey_at = [](const cv::Mat& img, int x, int y) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
    return (p[0] + p[1] + p[2]) / 3.0;
  };
  const cv::Mat plain = Render(s, 0.0, false, nullptr);
  s.lighting.floor_mirror = 0.5;
  s.corridor.window_width = 1.2;
  const cv::Mat mirrored = Render(s, 0.0, false, nullptr);
  // The leaf (4.0 to 4.9 m ahead, 1.1 m left and set back 0.1 m) 0.3 m above the floor, seen
  // mirrored in it: the camera (1.105 m up) sees its middle's reflection 1.405 m below eye level.
  const int u = int(std::lround(kCx - kF * 1.15 / 4.45)),
            v = int(std::lround(kCy + kF * 1.405 / 4.45));
  EXPECT_LT(grey_at(mirrored, u, v), grey_at(plain, u, v) - 20)
      << "the dark leaf darkens the floor below it";
  // The white wall 7 m ahead, mirrored the same way, darkens the floor far less, if at all.
  const int uw = int(std::lround(kCx - kF * 1.1 / 7)), vw = int(std::lround(kCy + kF * 1.405 / 7));
  EXPECT_GT(grey_at(mirrored, uw, vw) - grey_at(plain, uw, vw),
            grey_at(mirrored, u, v) - grey_at(plain, u, v) + 20);
  // Above the floor nothing changes: the leaf itself.
  EXPECT_EQ(grey_at(mirrored, u, 300), grey_at(plain, u, 300));
  // The window: daylight at the middle of the end wall, 29.5 m ahead, 1.5 m up.
  const int vwin = int(std::lround(kCy - kF * (1.5 - 1.105) / 29.5));
  EXPECT_GT(grey_at(mirrored, 320, vwin), 245);
  EXPECT_LT(grey_at(plain, 320, vwin), 235);
}

TEST(Renderer, RadialDistortionBendsTheImageAndTheTruthAlike) {
  Scene s = QuietScene();
  s.camera.k1 = -0.15;  // barrel
  Doorway d;
  d.at = 5.0;
  d.width = 0.9;
  d.trim_width = 0;
  s.doors.push_back(d);
  FrameTruth truth;
  const cv::Mat img = Render(s, 0.0, false, &truth);
  const Intrinsics k = MakeIntrinsics(s.camera);
  const cv::Point2d corner = Distort(k, {kCx - kF * 1.1 / 4.5, kCy + kF * 1.105 / 4.5});
  EXPECT_NEAR(truth.objects[0].left_bottom.x, corner.x, 0.01);
  EXPECT_NEAR(truth.objects[0].left_bottom.y, corner.y, 0.01);
  EXPECT_GT(corner.x, kCx - kF * 1.1 / 4.5 + 2);  // pulled towards the centre (2.4 px)
  // The wall-to-leaf edge where the distorted jamb crosses a row.
  const cv::Point2d mid = Distort(k, {kCx - kF * 1.1 / 4.5, 300});
  const int row = int(std::lround(mid.y));
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  const int x0 = int(mid.x) - 12, x1 = int(mid.x) + 12;
  const double wall = grey.at<uchar>(row, x0), leaf = grey.at<uchar>(row, x1),
               half = (wall + leaf) / 2;
  double edge = -1;
  for (int x = x0; x < x1; ++x) {
    const double a = grey.at<uchar>(row, x), b = grey.at<uchar>(row, x + 1);
    if (a >= half && b < half) edge = x + (a - half) / (a - b);
  }
  EXPECT_NEAR(edge, mid.x, 1.0);
}

TEST(Renderer, JpegArtefactsAreOptional) {
  Scene s = QuietScene();
  Doorway d;
  d.at = 4.0;
  s.doors.push_back(d);
  const cv::Mat clean = Render(s, 0.0, false, nullptr);
  s.camera.jpeg_quality = 40;
  const cv::Mat jpeg = Render(s, 0.0, false, nullptr);
  EXPECT_GT(cv::norm(clean, jpeg, cv::NORM_L1), 0);
  EXPECT_GT(cv::PSNR(clean, jpeg), 28);  // the same picture, compressed
}

TEST(Renderer, LaserStripeLandsOnTheTriangulatedRowOfAFlatWall) {
  for (const double pitch : {0.0, 0.5, 1.5}) {
    for (const double distance : {1.0, 2.0, 3.5}) {
      Scene s = QuietScene();
      s.corridor.length = 1.0 + distance;  // end wall `distance` ahead of the laser
      s.path.start = 1.0;
      s.path.end = 1.5;
      s.rig.laser_pitch_deg = pitch;
      FrameTruth truth;
      const cv::Mat on = Render(s, 0.0, true, &truth);
      const cv::Mat off = Render(s, 0.0, false, nullptr);
      // Camera 0.305 m above the laser sheet, pitched down by `pitch` relative to it.
      const double v = kCy + kF * std::tan(std::atan(0.305 / distance) - DegToRad(pitch));
      ASSERT_EQ(truth.laser.row.size(), 640u);
      for (int x = 170; x <= 470; x += 50) {  // columns that see the end wall at 3.5 m
        EXPECT_NEAR(truth.laser.row[x], v, 0.05) << "column " << x << " at " << distance << " m";
        EXPECT_NEAR(truth.laser.z_m[x], distance, 1e-3);
        // The drawn stripe: centroid of the red difference around the expected row.
        double sum = 0, moment = 0;
        for (int y = int(v) - 5; y <= int(v) + 5; ++y) {
          const double r = std::max(0, on.at<cv::Vec3b>(y, x)[2] - off.at<cv::Vec3b>(y, x)[2]);
          sum += r;
          moment += r * y;
        }
        ASSERT_GT(sum, 50) << "no stripe in column " << x;
        EXPECT_NEAR(moment / sum, v, 0.3) << "column " << x << " at " << distance << " m";
      }
      // The laser draws the stripe and nothing else: away from its row the laser-on frame is
      // the laser-off frame to the pixel, and the off frame has no laser truth.
      FrameTruth off_truth;
      Render(s, 0.0, false, &off_truth);
      for (const float r : off_truth.laser.row)
        EXPECT_TRUE(std::isnan(r)) << "laser truth with the laser off";
      cv::Mat differs;
      const cv::Rect end_wall(170, 0, 301, on.rows);  // the columns that see the end wall
      cv::compare(on(end_wall), off(end_wall), differs, cv::CMP_NE);
      cv::Mat any;
      cv::reduce(differs.reshape(1, differs.rows), any, 1, cv::REDUCE_MAX);  // per row
      for (int y = 0; y < any.rows; ++y) {
        if (std::abs(y - v) > 8) {
          EXPECT_EQ(any.at<uchar>(y), 0)
              << "row " << y << " changed by the laser at " << distance << " m";
        }
      }
    }
  }
}

TEST(Renderer, StripeMatchesItsGroundTruthAtDefaultNoise) {
  std::string error;
  auto source = OpenSimSource("sim:corridor", {}, &error);
  ASSERT_TRUE(source) << error;
  FrameTruth truth;
  const cv::Mat on = source->RenderFrame(60, true, &truth);
  const cv::Mat off = source->RenderFrame(60, false, nullptr);
  double sq = 0;
  int n = 0;
  for (int x = 0; x < 640; ++x) {
    const float v = truth.laser.row[x];
    if (!std::isfinite(v) || v < 6 || v > 473) continue;
    double sum = 0, moment = 0, peak = 0;
    for (int y = int(std::lround(v)) - 4; y <= int(std::lround(v)) + 4; ++y) {
      const double r = std::max(0, on.at<cv::Vec3b>(y, x)[2] - off.at<cv::Vec3b>(y, x)[2] - 4);
      sum += r, moment += r * y, peak = std::max(peak, r);
    }
    if (peak < 20) continue;  // washed out or too dim: issue 5's extractor rejects these
    sq += std::pow(moment / sum - v, 2);
    ++n;
  }
  ASSERT_GT(n, 300);
  EXPECT_LT(std::sqrt(sq / n), 0.3) << n << " columns";
}

TEST(Renderer, GroundTruthRoundTripsThroughJson) {
  std::string error;
  auto source = OpenSimSource("sim:corridor", {}, &error);
  ASSERT_TRUE(source) << error;
  FrameTruth truth;
  source->RenderFrame(75, true, &truth);
  ASSERT_GE(truth.objects.size(), 8u);
  const std::string text = TruthToJson(truth).dump();
  const auto back = TruthFromJson(nlohmann::json::parse(text), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(*back == truth);
  EXPECT_EQ(TruthToJson(*back).dump(), text);
  FrameTruth changed = *back;
  changed.objects[2].bbox.x += 0.5;
  EXPECT_FALSE(changed == truth);
  EXPECT_FALSE(TruthFromJson(nlohmann::json::parse(R"({"frame": 1})"), &error));
  EXPECT_NE(error.find("not a ground-truth record"), std::string::npos);
}

TEST(Renderer, IsDeterministicPerSeedAndFrame) {
  std::string error;
  auto a = OpenSimSource("sim:corridor", {}, &error);
  auto b = OpenSimSource("sim:corridor", {}, &error);
  SourceOptions other;
  other.sim_seed = 99;
  auto c = OpenSimSource("sim:corridor", other, &error);
  const cv::Mat fa = a->RenderFrame(40, false, nullptr);
  EXPECT_EQ(cv::norm(fa, b->RenderFrame(40, false, nullptr), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(fa, c->RenderFrame(40, false, nullptr), cv::NORM_L1), 0);
  EXPECT_GT(cv::norm(fa, a->RenderFrame(41, false, nullptr), cv::NORM_L1), 0);
}

TEST(SimSource, SeekingGivesTheSamePixelsAsReadingInOrder) {
  std::string error;
  auto source = OpenSimSource("sim:elevator", {}, &error);
  ASSERT_TRUE(source) << error;
  cv::Mat sequential;
  for (int i = 0; i <= 30; ++i) sequential = source->Read().image;
  ASSERT_TRUE(source->Seek(30));
  const FrameRead again = source->Read();
  EXPECT_EQ(again.index, 30);
  EXPECT_EQ(cv::norm(sequential, again.image, cv::NORM_INF), 0);
  EXPECT_FALSE(source->Seek(source->FrameCount()));
}

TEST(SimSource, TrapsAndDoorsAreInTheTruthWithTheirTypes) {
  std::string error;
  auto source = OpenSimSource("sim:cabinet", {}, &error);
  ASSERT_TRUE(source) << error;
  source->Read();
  int cabinets = 0, doors = 0;
  for (const ObjectTruth& o : source->LastTruth().objects) {
    if (o.kind == ObjectKind::kTrap && o.type == "cabinet" && o.Seen()) ++cabinets;
    if (o.kind == ObjectKind::kDoor) ++doors;
  }
  EXPECT_GE(cabinets, 2);
  EXPECT_EQ(doors, 1);
  // Frame count follows the path: (12.5 - 0.5) m at 0.8 m/s and 15 fps, plus frame 0.
  EXPECT_EQ(source->FrameCount(), 226);
  SourceOptions fast;
  fast.sim_speed = 1.6;
  EXPECT_EQ(OpenSimSource("sim:cabinet", fast, &error)->FrameCount(), 113);
}

}  // namespace
}  // namespace lintel::sim
