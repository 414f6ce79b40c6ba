// Detection quality on the shared DoorDetect development set (skipped when it is absent).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/metrics/set_metrics.h"
#include "core/params/param_table.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

// Through the shared engine (the one eval, the metrics panel and the tuner count with).
SetMetrics Evaluate(Preset preset) {
  const std::string root = std::string(LINTEL_SHARED_DATA_DIR) + "/doors";
  std::string error;
  const auto set = LoadImageSet(root + "/images", root + "/labels", FrameFit::kFit, {}, &error);
  EXPECT_TRUE(set) << error;
  if (!set) return {};
  EXPECT_TRUE(set->problems.empty());
  return EvaluateSet(*set, MakePreset(preset), {});
}

class DoorsDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(std::string(LINTEL_SHARED_DATA_DIR) + "/doors/images")) {
      GTEST_SKIP() << "SKIPPED: " << LINTEL_SHARED_DATA_DIR << "/doors not present";
    }
  }
};

TEST_F(DoorsDataset, DefaultPresetReachesRecallAndPrecisionTargets) {
  const SetMetrics s = Evaluate(Preset::kDefault);
  EXPECT_EQ(s.items, 133);
  // No worse than before the real-corridor cues (recall 0.381, precision 0.368): the corridor's
  // leaves and far-end filter must not cost the head-on photos.
  EXPECT_GE(s.Recall(), 0.380);
  EXPECT_GE(s.Precision(), 0.368);
}

TEST_F(DoorsDataset, ThesisPresetStaysNearThePublishedPortsFigures) {
  // A faithful port measured recall 0.08 and precision 0.20; ours lands near it.
  const SetMetrics s = Evaluate(Preset::kThesis);
  EXPECT_GE(s.Recall(), 0.02);
  EXPECT_LE(s.Recall(), 0.15);
  EXPECT_LE(s.Precision(), 0.30);
}

}  // namespace
}  // namespace lintel

namespace lintel {
namespace {

// The real corridor walk c270_2, dev half (frames 0-239, labels in shared/data). The video has
// no licence and is never in the project: LINTEL_CORRIDOR_VIDEO names it (see
// shared/data/corridor-c270_2/README.md for how to fetch it); without it, SKIPPED.
class RealCorridor : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* video = std::getenv("LINTEL_CORRIDOR_VIDEO");
    labels_ = std::string(LINTEL_SHARED_DATA_DIR) + "/corridor-c270_2/labels-dev.jsonl";
    if (!video || !fs::is_regular_file(video) || !fs::is_regular_file(labels_))
      GTEST_SKIP() << "SKIPPED: set LINTEL_CORRIDOR_VIDEO to c270_2.mp4 (and have " << labels_
                   << ")";
    video_ = video;
  }
  SetMetrics Evaluate(Preset preset) {
    std::string error;
    const auto set = LoadVideoSet(video_, labels_, FrameFit::kFit, 0, 239, {}, &error);
    EXPECT_TRUE(set) << error;
    if (!set) return {};
    EXPECT_EQ(set->items.size(), 16u);
    return EvaluateSet(*set, MakePreset(preset), {});
  }
  std::string video_, labels_;
};

TEST_F(RealCorridor, DefaultFindsSevenInTenNearDoorsAtUnderAThirdOfAFalsePositivePerFrame) {
  const SetMetrics s = Evaluate(Preset::kDefault);
  std::printf("real corridor, frames 0-239: recall %.3f (%d of %d), %.3f false positives/frame\n",
              s.Recall(), s.true_positives, s.doors, s.FalsePositivesPerItem());
  EXPECT_EQ(s.doors, 41);
  EXPECT_GE(s.Recall(), 0.70);
  EXPECT_LE(s.FalsePositivesPerItem(), 0.30);
}

TEST_F(RealCorridor, TheThesisPortFindsAlmostNone) {
  const SetMetrics s = Evaluate(Preset::kThesis);
  EXPECT_LE(s.Recall(), 0.15);
}

}  // namespace
}  // namespace lintel
