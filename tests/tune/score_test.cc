// The candidate score's parts respond to the evidence they name.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/candidate_score.h"
#include "core/detect/pipeline.h"
#include "core/params/param_table.h"
#include "tests/support/test_scenes.h"

namespace lintel {
namespace {

// A candidate in a 320x240 working image with straight edges drawn where its lines are.
struct Drawn {
  cv::Mat vertical = cv::Mat::zeros(240, 320, CV_8U);
  cv::Mat horizontal = cv::Mat::zeros(240, 320, CV_8U);
  DoorCandidate door;
};

Drawn FullEvidence(uchar strength = 60) {
  Drawn d;
  d.door.left_jamb = {{100, 220}, {100, 40}};
  d.door.right_jamb = {{175, 220}, {175, 40}};
  d.door.lintel = {{100, 40}, {175, 40}};
  d.door.bbox = {100, 40, 75, 180};  // aspect 2.4
  cv::line(d.vertical, {100, 220}, {100, 40}, strength);
  cv::line(d.vertical, {175, 220}, {175, 40}, strength);
  cv::line(d.horizontal, {100, 40}, {175, 40}, strength);
  return d;
}

const ScoreParams kParams = MakePreset(Preset::kDefault).score;

TEST(CandidateScore, FullEvidenceScoresNearOne) {
  const Drawn d = FullEvidence();
  const ScoreParts p = MeasureEvidence(d.door, d.vertical, d.horizontal, 13, kParams);
  EXPECT_NEAR(p.jamb_length, 1.0, 1e-6);
  EXPECT_NEAR(p.straightness, 1.0, 1e-6);
  EXPECT_NEAR(p.coverage, 1.0, 1e-6);
  EXPECT_NEAR(p.corners, 1.0, 1e-6);
  EXPECT_NEAR(p.edges, 1.0, 1e-6);   // 60 > edge_full 40
  EXPECT_NEAR(p.aspect, 1.0, 0.01);  // 180 / 75 = 2.4
  EXPECT_FALSE(p.border);
  EXPECT_GT(CombineScore(p, kParams), 0.99f);
}

TEST(CandidateScore, EachPartFallsWithItsEvidence) {
  const Drawn full = FullEvidence();
  const ScoreParts base = MeasureEvidence(full.door, full.vertical, full.horizontal, 13, kParams);

  Drawn gapped = FullEvidence();  // the lintel edge missing over its middle half
  cv::line(gapped.horizontal, {119, 40}, {156, 40}, 0);
  const ScoreParts g =
      MeasureEvidence(gapped.door, gapped.vertical, gapped.horizontal, 13, kParams);
  EXPECT_NEAR(g.coverage, 0.5, 0.05);
  EXPECT_EQ(g.corners, base.corners);  // both ends still reach the jambs

  Drawn short_lintel = FullEvidence();  // edge stops 10 px short of the right jamb top
  cv::line(short_lintel.horizontal, {166, 40}, {175, 40}, 0);
  const ScoreParts s = MeasureEvidence(short_lintel.door, short_lintel.vertical,
                                       short_lintel.horizontal, 13, kParams);
  EXPECT_LT(s.corners, 0.7f);

  Drawn jagged = FullEvidence();  // the left jamb's edge zig-zags 2 px off its line
  jagged.vertical.setTo(0);
  for (int y = 40; y <= 220; ++y) jagged.vertical.at<uchar>(y, (y / 6) % 2 ? 102 : 98) = 60;
  cv::line(jagged.vertical, {175, 220}, {175, 40}, 60);
  const ScoreParts j =
      MeasureEvidence(jagged.door, jagged.vertical, jagged.horizontal, 13, kParams);
  EXPECT_NEAR(j.straightness, 0.5, 0.05);  // one jamb straight, one not

  Drawn faint = FullEvidence(10);
  const ScoreParts f = MeasureEvidence(faint.door, faint.vertical, faint.horizontal, 13, kParams);
  EXPECT_NEAR(f.edges, 10.0 / 40.0, 0.01);

  Drawn wide = FullEvidence();
  wide.door.bbox.width = 180;  // square: aspect 1
  const ScoreParts w = MeasureEvidence(wide.door, wide.vertical, wide.horizontal, 13, kParams);
  EXPECT_LT(w.aspect, 0.25f);

  for (const ScoreParts* p : {&g, &s, &j, &f, &w}) {
    EXPECT_LT(CombineScore(*p, kParams), CombineScore(base, kParams));
  }
}

TEST(CandidateScore, WeightsSelectParts) {
  ScoreParts p;
  p.coverage = 1;  // everything else 0
  ScoreParams only_coverage = kParams;
  only_coverage.w_jamb_length = only_coverage.w_straightness = only_coverage.w_corners = 0;
  only_coverage.w_edges = only_coverage.w_aspect = 0;
  EXPECT_FLOAT_EQ(CombineScore(p, only_coverage), 1.f);
  EXPECT_NEAR(CombineScore(p, kParams), 1.0 / 6, 1e-6);
  p.border = true;
  EXPECT_FLOAT_EQ(CombineScore(p, only_coverage), static_cast<float>(kParams.border_factor));
}

TEST(CandidateScore, ThresholdDropsCandidatesBelowIt) {
  const test::DrawnDoor drawn = test::DrawDoor();
  DetectorParams p = MakePreset(Preset::kDefault);
  const FrameResult all = DetectDoorways(drawn.frame, p);
  ASSERT_FALSE(all.doors.empty());
  for (size_t i = 1; i < all.doors.size(); ++i)
    EXPECT_GE(all.doors[i - 1].score, all.doors[i].score);
  p.score.min = all.doors.front().score + 1e-3;
  EXPECT_TRUE(DetectDoorways(drawn.frame, p).doors.empty());
  p.score.min = all.doors.back().score;
  EXPECT_EQ(DetectDoorways(drawn.frame, p).doors.size(), all.doors.size());
}

}  // namespace
}  // namespace lintel
