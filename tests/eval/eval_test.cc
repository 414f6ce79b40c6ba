// YOLO labels and the matching rule.
#include "core/eval/eval.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/metrics/set_metrics.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

std::string WriteTemp(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(YoloLabels, ParsesNormalisedBoxes) {
  const test::TempDir tmp("eval");
  std::string error;
  const auto boxes = LoadYoloLabels(
      WriteTemp(tmp, "ok.txt", "0 0.5 0.5 0.2 0.4\n\n2 0.1 0.1 0.1 0.1\n"), {1000, 500}, &error);
  ASSERT_TRUE(boxes) << error;
  ASSERT_EQ(boxes->size(), 2u);
  EXPECT_FLOAT_EQ((*boxes)[0].box.x, 400);
  EXPECT_FLOAT_EQ((*boxes)[0].box.height, 200);
  EXPECT_EQ((*boxes)[1].cls, 2);
}

TEST(YoloLabels, BadLineNamesFileAndLine) {
  const test::TempDir tmp("eval");
  std::string error;
  const std::string path = WriteTemp(tmp, "bad.txt", "0 0.5 0.5 0.2 0.4\n0 0.5 wide\n");
  EXPECT_FALSE(LoadYoloLabels(path, {100, 100}, &error));
  EXPECT_NE(error.find(path + ":2:"), std::string::npos) << error;
  EXPECT_FALSE(LoadYoloLabels("/nonexistent/x.txt", {100, 100}, &error));
  // A width of 4e75 (the fuzzer's find) is not a fraction of the image: refused, not infinite.
  const std::string huge = WriteTemp(tmp, "huge.txt", "4 0 0 4" + std::string(75, '8') + " 0.5\n");
  EXPECT_FALSE(LoadYoloLabels(huge, {640, 480}, &error));
  EXPECT_NE(error.find(huge + ":1:"), std::string::npos) << error;
}

TEST(ScoreImage, OneDetectionPerDoorAndHardNegatives) {
  const std::vector<LabelBox> labels = {{0, {100, 100, 100, 200}}, {2, {400, 100, 80, 80}}};
  // Two detections on the door (one is a duplicate), one on the cabinet, one on empty wall.
  const std::vector<cv::Rect2f> dets = {
      {105, 105, 95, 190}, {110, 120, 90, 160}, {400, 100, 80, 90}, {600, 0, 10, 10}};
  const ImageScore s = ScoreImage(dets, labels, 0.3);
  EXPECT_EQ(s.doors, 1);
  EXPECT_EQ(s.true_positives, 1);
  EXPECT_EQ(s.false_positives, 3);
  EXPECT_EQ(s.hard_negative_hits, 1);
  EXPECT_TRUE(s.missed.empty());
  const ImageScore none = ScoreImage({}, labels, 0.3);
  EXPECT_EQ(none.missed, std::vector<int>{0});
  // The totals over both images, as eval and the metrics panel count them.
  LabelledItem item;
  item.labels = labels;
  const SetMetrics sum = Summarise(
      {ScoreItem(item, dets, {0.9f, 0.8f, 0.7f, 0.6f}, {}), ScoreItem(item, {}, {}, {})}, {0, 1});
  EXPECT_DOUBLE_EQ(sum.Recall(), 0.5);
  EXPECT_DOUBLE_EQ(sum.Precision(), 0.25);
  EXPECT_DOUBLE_EQ(sum.FalsePositivesPerItem(), 1.5);
  EXPECT_EQ(sum.hard_negative_hits, 1);
  ASSERT_EQ(sum.curve.size(), 4u);
  EXPECT_EQ(sum.curve[0].true_positives, 1);  // the best-scored detection is the door
  EXPECT_DOUBLE_EQ(sum.best.f1, 2.0 / 3.0);   // keeping only it: 1 of 2 doors, 1 of 1 right
}

}  // namespace
}  // namespace lintel
