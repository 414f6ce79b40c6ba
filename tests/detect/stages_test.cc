// Each stage on drawn doorways with known jambs and lintel.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/chain_segments.h"
#include "core/detect/edges.h"
#include "core/detect/pipeline.h"
#include "core/detect/preprocess.h"
#include "core/detect/result_json.h"
#include "core/params/param_table.h"
#include "tests/support/test_scenes.h"

namespace lintel {
namespace {

constexpr float kTolerancePx = 2.0f;  // frame pixels

// Distance from a frame point to the nearest end of any segment (working px scaled by k).
float NearestEnd(const Segments& segs, cv::Point2f p, double k) {
  float best = 1e9f;
  for (const Segment& s : segs) {
    best =
        std::min({best, float(cv::norm(s.a * float(k) - p)), float(cv::norm(s.b * float(k) - p))});
  }
  return best;
}

TEST(Preprocess, HalvesAndGreys) {
  const auto door = test::DrawDoor();
  const cv::Mat w = Preprocess(door.frame);
  EXPECT_EQ(w.size(), cv::Size(320, 240));
  EXPECT_EQ(w.type(), CV_8UC1);
}

TEST(Preprocess, BrightensOnlyADarkWorkingImageAndLeavesItsInputAlone) {
  const cv::Mat dark(240, 320, CV_8UC1, cv::Scalar(30));
  const cv::Mat out = Brighten(dark, 90, 2);
  EXPECT_EQ(out.at<uint8_t>(10, 10), 60);  // capped at 2x, not 3x
  EXPECT_EQ(dark.at<uint8_t>(10, 10), 30);
  EXPECT_EQ(Brighten(dark, 90, 8).at<uint8_t>(10, 10), 90);
  const cv::Mat bright(240, 320, CV_8UC1, cv::Scalar(120));
  EXPECT_EQ(Brighten(bright, 90, 3).data, bright.data);  // never darkened: the same image
  EXPECT_EQ(Brighten(dark, 0, 3).data, dark.data);       // off
}

TEST(Pipeline, AnUnderexposedDoorIsFoundOnlyWhenTheWorkingImageIsBrightened) {
  const auto door = test::DrawDoor();
  cv::Mat dim;
  door.frame.convertTo(dim, -1, 0.07);  // about a fourteenth of the light: grey levels 4 to 14
  DetectorParams p;
  p.geometry.max_gain = 8;
  const FrameResult with_gain = DetectDoorways(dim, p);
  p.geometry.gain_to_mean = 0;
  const FrameResult without = DetectDoorways(dim, p);
  EXPECT_TRUE(without.doors.empty());
  ASSERT_EQ(with_gain.doors.size(), 1u);
  const cv::Rect2f box = DoorBoxesInSource(with_gain, {})[0];
  EXPECT_NEAR(box.x, door.left_top.x, 6);
  EXPECT_NEAR(box.x + box.width, door.right_top.x, 6);
}

TEST(Edges, SobelXMarksJambColumnsOnly) {
  const auto door = test::DrawDoor();
  const cv::Mat w = Preprocess(door.frame);
  const Gradients g = ComputeGradients(w);
  const cv::Mat e = VerticalEdges(w, &g, VerticalParams{});
  // A jamb at frame x=220 is at working x=110: the edge is one pixel wide there, mid-height.
  const int row = 130;
  int on = 0, near_jamb = 0;
  for (int x = 0; x < e.cols; ++x) {
    if (e.at<uint8_t>(row, x)) {
      ++on;
      near_jamb += std::abs(x - 110) <= 1 || std::abs(x - 210) <= 1;
    }
  }
  EXPECT_EQ(on, 2);
  EXPECT_EQ(near_jamb, 2);
}

TEST(ChainSegments, FindsTiltedLineAndRejectsSteepOne) {
  cv::Mat edges = cv::Mat::zeros(240, 320, CV_8U);
  for (int y = 20; y <= 200; ++y) edges.at<uint8_t>(y, 100 + (y - 20) / 30) = 255;  // ~1.9 deg
  for (int y = 20; y <= 200; ++y) edges.at<uint8_t>(y, 200 + (y - 20) / 3) = 255;   // ~18 deg
  ChainOptions o;
  o.min_length = 40;
  o.max_tilt_deg = 6;
  const Segments segs = TraceVerticalSegments(edges, o);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_NEAR(segs[0].b.y, 20, 1);
  EXPECT_NEAR(segs[0].a.y, 200, 1);
  EXPECT_NEAR(segs[0].b.x, 100, 1);
  EXPECT_NEAR(segs[0].a.x, 106, 1);
}

TEST(ChainSegments, BridgesGapsUpToMaxGap) {
  cv::Mat edges = cv::Mat::zeros(240, 320, CV_8U);
  for (int y = 10; y <= 200; ++y) {
    if (y < 100 || y > 103) edges.at<uint8_t>(y, 50) = 255;  // 4-row gap
  }
  ChainOptions o;
  o.min_length = 40;
  o.max_gap = 4;
  EXPECT_EQ(TraceVerticalSegments(edges, o).size(), 1u);
  o.max_gap = 3;
  EXPECT_EQ(TraceVerticalSegments(edges, o).size(), 2u);
}

TEST(ChainSegments, HorizontalTracerFollowsSteepLintels) {
  cv::Mat edges = cv::Mat::zeros(240, 320, CV_8U);
  cv::line(edges, {40, 30}, {120, 150}, cv::Scalar(255));  // slope 1.5
  ChainOptions o;
  o.min_length = 15;
  o.max_slope = 2.0;
  const Segments segs = TraceHorizontalSegments(edges, o);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_NEAR(segs[0].a.x, 40, 1.5);
  EXPECT_NEAR(segs[0].b.y, 150, 2);
  o.max_slope = 0.75;
  EXPECT_TRUE(TraceHorizontalSegments(edges, o).empty());
}

class PresetTest : public ::testing::TestWithParam<Preset> {};

TEST_P(PresetTest, FindsDrawnFrontalDoorWithin2Px) {
  const auto door = test::DrawDoor();
  const FrameResult r = DetectDoorways(door.frame, MakePreset(GetParam()));
  const double k = r.working_to_frame;
  // Jambs and lintel ends: the inner edges of the drawn opening, within 2 frame pixels
  // (one working pixel of the half-resolution image, plus the edge operator's offset).
  EXPECT_LE(NearestEnd(r.merged_vertical, door.left_top, k), kTolerancePx + 2);
  EXPECT_LE(NearestEnd(r.merged_vertical, door.right_top, k), kTolerancePx + 2);
  ASSERT_GE(r.doors.size(), 1u);
  const DoorCandidate& d = r.doors.front();
  EXPECT_NEAR(d.left_jamb.b.x * k, door.left_top.x, kTolerancePx);
  EXPECT_NEAR(d.right_jamb.b.x * k, door.right_top.x, kTolerancePx);
  EXPECT_NEAR(d.left_jamb.b.y * k, door.left_top.y, kTolerancePx + 2);
  EXPECT_NEAR(d.lintel.a.y * k, door.left_top.y, kTolerancePx + 2);
  EXPECT_NEAR(d.lintel.b.y * k, door.right_top.y, kTolerancePx + 2);
  ASSERT_EQ(r.timings.size(), StageNames().size());
  for (size_t i = 0; i < r.timings.size(); ++i) EXPECT_EQ(r.timings[i].stage, StageNames()[i]);
}

INSTANTIATE_TEST_SUITE_P(BothPresets, PresetTest,
                         ::testing::Values(Preset::kDefault, Preset::kThesis),
                         [](const auto& param_info) {
                           return param_info.param == Preset::kDefault ? "Default" : "Thesis";
                         });

TEST(Pipeline, PerspectiveLintelBeyondThesisSlopeFoundOnlyByDefault) {
  // Right jamb top 150 px lower than the left over 180 px: lintel slope 0.83 (> 0.75).
  const auto door = test::DrawDoor(200, 380, 40, 460, 150);
  const FrameResult def = DetectDoorways(door.frame, MakePreset(Preset::kDefault));
  ASSERT_GE(def.doors.size(), 1u);
  EXPECT_NEAR(def.doors[0].lintel.b.y * def.working_to_frame, door.right_top.y, 4);
  const FrameResult thesis = DetectDoorways(door.frame, MakePreset(Preset::kThesis));
  EXPECT_TRUE(thesis.doors.empty());
}

TEST(Pipeline, BlankWallHasNoCandidateAndSkipsHorizontalStages) {
  const cv::Mat wall(480, 640, CV_8UC3, cv::Scalar(180, 180, 180));
  const FrameResult r = DetectDoorways(wall, MakePreset(Preset::kDefault));
  EXPECT_TRUE(r.doors.empty());
  EXPECT_TRUE(r.horizontal_edges.empty());
}

TEST(Pipeline, ScaleWithImageFindsTheSameDoorAtDoubleResolution) {
  const auto door = test::DrawDoor();
  cv::Mat big;
  cv::resize(door.frame, big, cv::Size(1280, 960), 0, 0, cv::INTER_LINEAR);
  const FrameResult r = DetectDoorways(big, MakePreset(Preset::kDefault));
  ASSERT_GE(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].left_jamb.b.x * r.working_to_frame, 2 * door.left_top.x, 4);
}

}  // namespace
}  // namespace lintel
