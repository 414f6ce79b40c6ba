// `default` on the development buildings (issue 30), building by building, whichever of them
// are here: the suite in resources/buildings, its images found through LINTEL_SHARED_DATA,
// LINTEL_BUILDINGS and LINTEL_CORRIDOR_VIDEO (or the suite's defaults beside the checkout).
// Each building present must keep at least the near, fully visible door recall it has and at
// most its false positives per item (the figures the README's per-building table gives), so a
// change to the detector that costs any building a door, or adds false positives there, fails
// here and has to be argued for. A building whose data is not here is named as SKIPPED. The
// issue's targets (the worst building 0.70 at 0.30, c270_2 0.85 at 0.15) are printed against
// the figures, not asserted: they are not met (see the README).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "core/metrics/suite.h"
#include "core/params/param_table.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

struct Floor {
  double recall;           // at least
  double false_positives;  // at most, per item
};

// `default`'s figures of 2026-12-22 (eval --suite resources/buildings/dev.suite.json), recall
// rounded down and false positives up to two places.
const std::map<std::string, Floor>& Floors() {
  static const std::map<std::string, Floor> floors = {
      {"c270_2", {0.80, 0.26}},     {"UC Santa Cruz", {0.22, 0.46}}, {"Haifa", {0.36, 0.06}},
      {"DeepDoors2", {0.50, 0.41}}, {"DoorDetect", {0.48, 0.52}},
  };
  return floors;
}

TEST(DevelopmentBuildings, DefaultKeepsEachBuildingsRecallAndFalsePositives) {
  const fs::path suite_file = fs::path(LINTEL_FIXTURES_DIR).parent_path().parent_path() /
                              "resources/buildings/dev.suite.json";
  std::string error;
  const auto suite = LoadSuite(suite_file.string(), &error);
  ASSERT_TRUE(suite) << error;
  const SuiteData data = LoadSuiteData(*suite, FrameFit::kFit, {});
  for (const std::string& s : data.skipped) std::printf("%s\n", s.c_str());  // "B: SKIPPED, why"
  if (data.sets.empty()) GTEST_SKIP() << "SKIPPED: no development building's data is here";
  const SuiteMetrics m = EvaluateSuite(data, MakePreset(Preset::kDefault), {});
  double worst = 1;
  for (const auto& [building, metrics] : m.buildings) {
    const auto floor = Floors().find(building);
    ASSERT_NE(floor, Floors().end()) << building << ": a building without its figures here";
    std::printf("%-14s recall %.3f (at least %.2f), false positives %.3f an item (at most %.2f)\n",
                building.c_str(), metrics.Recall(), floor->second.recall,
                metrics.FalsePositivesPerItem(), floor->second.false_positives);
    EXPECT_GE(metrics.Recall(), floor->second.recall) << building;
    EXPECT_LE(metrics.FalsePositivesPerItem(), floor->second.false_positives) << building;
    worst = std::min(worst, metrics.Recall());
  }
  std::printf(
      "issue 30's target: the worst building >= 0.70 recall at <= 0.30 false positives; "
      "worst here %.3f (%s): %s\n",
      worst, m.worst_recall.c_str(), worst >= 0.70 ? "met" : "not met");
}

}  // namespace
}  // namespace lintel
