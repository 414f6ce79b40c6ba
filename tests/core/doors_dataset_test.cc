// Detection quality on the shared DoorDetect development set (skipped when it is absent).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/metrics/set_metrics.h"
#include "core/param_table.h"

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
  EXPECT_GE(s.Recall(), 0.30);
  EXPECT_GE(s.Precision(), 0.30);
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
