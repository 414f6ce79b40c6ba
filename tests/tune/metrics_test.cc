// Set-wide metrics: the precision-recall curve is exactly what each threshold gives, the
// totals agree with the per-frame scorers, bad items are skipped and named, and a run can
// be cancelled.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/eval/sim_eval.h"
#include "core/metrics/set_metrics.h"
#include "core/params/param_table.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace lintel {
namespace {
namespace fs = std::filesystem;

const LabelledSet& CorridorSet() {
  static const LabelledSet set = [] {
    std::string error;
    auto s = LoadSimSet("sim:corridor", {}, 60, 2, {}, &error);
    EXPECT_TRUE(s) << error;
    return *s;
  }();
  return set;
}

TEST(SetMetrics, CurvePointsAreWhatEachThresholdGives) {
  const LabelledSet& set = CorridorSet();
  DetectorParams p = MakePreset(Preset::kDefault);
  const SetMetrics all = EvaluateSet(set, p, {});
  ASSERT_GT(all.curve.size(), 5u);
  EXPECT_EQ(all.curve.back().true_positives, all.true_positives);
  EXPECT_EQ(all.curve.back().false_positives, all.false_positives);
  for (size_t i : {size_t{0}, all.curve.size() / 3, all.curve.size() / 2, all.curve.size() - 2}) {
    const PrPoint& point = all.curve[i];
    p.score.min = point.threshold;
    const SetMetrics at = EvaluateSet(set, p, {});
    EXPECT_EQ(at.true_positives, point.true_positives) << "threshold " << point.threshold;
    EXPECT_EQ(at.false_positives, point.false_positives) << "threshold " << point.threshold;
    EXPECT_EQ(at.hard_negative_hits, point.hard_negatives);
    EXPECT_DOUBLE_EQ(at.Recall(), point.recall);
  }
  for (size_t i = 1; i < all.curve.size(); ++i) {
    EXPECT_LT(all.curve[i].threshold, all.curve[i - 1].threshold);
    EXPECT_GE(all.curve[i].recall, all.curve[i - 1].recall);
  }
  for (const PrPoint& point : all.curve) EXPECT_LE(point.f1, all.best.f1);
}

TEST(SetMetrics, SimTotalsMatchTheFrameScorer) {
  const LabelledSet& set = CorridorSet();
  const DetectorParams p = MakePreset(Preset::kDefault);
  const SetMetrics m = EvaluateSet(set, p, {});
  SimEvalSummary direct;
  for (const LabelledItem& item : set.items) {
    const FrameResult r = DetectInWorking(item.working.clone(), item.frame_size, p);
    direct.Add(ScoreSimFrame(DoorBoxesInSource(r, {}), *item.truth, {}), *item.truth);
  }
  EXPECT_EQ(m.items, direct.frames);
  EXPECT_EQ(m.doors, direct.required);
  EXPECT_EQ(m.true_positives, direct.true_positives);
  EXPECT_EQ(m.false_positives, direct.false_positives);
  EXPECT_EQ(m.hard_negative_hits, direct.trap_hits);
  EXPECT_EQ(m.optional_matches, direct.optional_matches);
  EXPECT_DOUBLE_EQ(m.Precision(), direct.Precision());
  EXPECT_GT(m.true_positives, 0);
}

TEST(SetMetrics, SubsetEqualsItsItems) {
  const LabelledSet& set = CorridorSet();
  const DetectorParams p = MakePreset(Preset::kDefault);
  const std::vector<int> subset = {1, 4, 9, 16, 25};
  const SetMetrics m = EvaluateSet(set, p, {}, &subset);
  EXPECT_EQ(m.items, 5);
  EXPECT_EQ(m.item_index, subset);
  int tp = 0;
  for (int i : subset) {
    for (const DetectionOutcome& d : EvaluateItem(set.items[size_t(i)], p, {}).detections)
      tp += d.true_positive;
  }
  EXPECT_EQ(m.true_positives, tp);
}

TEST(SetMetrics, CancelStopsWithWhatWasDone) {
  const LabelledSet& set = CorridorSet();
  std::atomic<bool> cancel{true};
  WorkControl control;
  control.cancel = &cancel;
  const SetMetrics none = EvaluateSet(set, MakePreset(Preset::kDefault), {}, nullptr, control);
  EXPECT_FALSE(none.complete);
  EXPECT_EQ(none.items, 0);
  std::atomic<bool> later{false};
  control.cancel = &later;
  control.progress = [&](int done, int) {
    if (done == 3) later = true;
  };
  const SetMetrics part = EvaluateSet(set, MakePreset(Preset::kDefault), {}, nullptr, control);
  EXPECT_FALSE(part.complete);
  EXPECT_GE(part.items, 3);
  EXPECT_LT(part.items, static_cast<int>(set.items.size()));
}

// A YOLO folder of drawn doorways, one corrupt image and one malformed label file.
void MakeImageSet(const fs::path& dir) {
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "labels");
  for (int i = 0; i < 4; ++i) {
    const test::DrawnDoor d = test::DrawDoor(180 + 20 * i, 400 + 20 * i, 80 + 5 * i, 440);
    const std::string stem = "door" + std::to_string(i);
    cv::imwrite((dir / "images" / (stem + ".png")).string(), d.frame);
    const double x0 = d.left_top.x, x1 = d.right_top.x, y0 = d.left_top.y, y1 = d.left_bottom.y;
    std::ofstream(dir / "labels" / (stem + ".txt"))
        << "0 " << (x0 + x1) / 2 / 640 << " " << (y0 + y1) / 2 / 480 << " " << (x1 - x0) / 640
        << " " << (y1 - y0) / 480 << "\n";
  }
  std::ofstream(dir / "images" / "broken.png") << "not a png";
  std::ofstream(dir / "labels" / "broken.txt") << "";
  cv::imwrite((dir / "images" / "badlabel.png").string(), test::DrawDoor().frame);
  std::ofstream(dir / "labels" / "badlabel.txt") << "0 0.5 0.5\n";
}

TEST(LabelledSet, ImagesLoadWithProblemsNamed) {
  const test::TempDir tmp("metrics");
  const fs::path& dir = tmp.path();
  MakeImageSet(dir);
  std::string error;
  EXPECT_EQ(GuessLabelsDir((dir / "images").string()), (dir / "labels").string());
  const auto set = LoadImageSet((dir / "images").string(), (dir / "labels").string(),
                                FrameFit::kFit, {}, &error);
  ASSERT_TRUE(set) << error;
  EXPECT_EQ(set->items.size(), 4u);
  ASSERT_EQ(set->problems.size(), 2u);
  EXPECT_NE(set->problems[0].find("badlabel.txt:1"), std::string::npos) << set->problems[0];
  EXPECT_NE(set->problems[1].find("broken.png: cannot decode"), std::string::npos)
      << set->problems[1];
  // Source indices follow the folder listing, which the GUI opens as a source.
  EXPECT_EQ(set->items[0].name, "door0.png");
  EXPECT_EQ(set->items[0].source_index, 2);  // badlabel.png, broken.png come first
  const SetMetrics m = EvaluateSet(*set, MakePreset(Preset::kDefault), {});
  EXPECT_EQ(m.doors, 4);
  EXPECT_GE(m.true_positives, 3);
  EXPECT_FALSE(LoadImageSet((dir / "labels").string(), (dir / "labels").string(), FrameFit::kFit,
                            {}, &error));
  EXPECT_NE(error.find("no images"), std::string::npos);
}

}  // namespace
}  // namespace lintel
