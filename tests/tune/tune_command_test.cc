// `lintel --no-gui tune` end to end: the outputs are written and usable, bad keys are
// refused before any work, and eval --summary agrees with the set metrics.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/config/config.h"
#include "core/metrics/set_metrics.h"
#include "core/params/param_table.h"

namespace lintel {
namespace {
namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out;
};

Outcome Lintel(const std::string& args) {
  Outcome r;
  FILE* p = ::popen((std::string(LINTEL_BINARY_PATH) + " --no-gui " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof(buf), p)) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TuneCommand, WritesConfigReportPlotAndHistory) {
  const fs::path dir = fs::temp_directory_path() / ("lintel_tune_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Outcome r =
      Lintel("tune --source sim:corridor --stride 6 --folds 2 --budget 12 --quiet --report-dir " +
             dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("## Cross-validation (2 folds)"), std::string::npos) << r.out;
  const ConfigLoad load = LoadConfigFile((dir / "tuned.json").string(), Config{});
  ASSERT_TRUE(load.config) << (load.errors.empty() ? "" : load.errors[0]);
  EXPECT_TRUE(Validate(load.config->detector).empty());
  const std::string report = Read(dir / "report.md");
  EXPECT_NE(report.find("| fold | train / test items"), std::string::npos);
  EXPECT_NE(report.find("## Parameters changed"), std::string::npos);
  const cv::Mat plot = cv::imread((dir / "search.png").string());
  EXPECT_EQ(plot.cols, 960);
  std::ifstream history(dir / "search.jsonl");
  int lines = 0;
  for (std::string line; std::getline(history, line); ++lines) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j.contains("objective"));
  }
  EXPECT_EQ(lines, 3 * 12);
  fs::remove_all(dir);
}

TEST(TuneCommand, RefusesUnknownAndNonNumericKeys) {
  Outcome r = Lintel(
      "tune --source sim:corridor --tune-keys vertical.edge_treshold --report-dir /nonexistent");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("did you mean vertical.edge_threshold"), std::string::npos) << r.out;
  r = Lintel("tune --source sim:corridor --tune-keys vertical.edge_op");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("not a numeric parameter"), std::string::npos) << r.out;
  r = Lintel("tune --images /tmp");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("tune needs --images DIR and --labels DIR"), std::string::npos) << r.out;
}

TEST(TuneCommand, EvalSummaryIsTheSetMetrics) {
  const fs::path summary =
      fs::temp_directory_path() / ("lintel_summary_" + std::to_string(::getpid()) + ".json");
  const Outcome r =
      Lintel("eval --source sim:corridor --max-frames 40 --quiet --summary " + summary.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(Read(summary));
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, 40, 1, {}, &error);
  ASSERT_TRUE(set) << error;
  const SetMetrics m = EvaluateSet(*set, MakePreset(Preset::kDefault), {});
  EXPECT_EQ(j["true_positives"], m.true_positives);
  EXPECT_EQ(j["false_positives"], m.false_positives);
  EXPECT_EQ(j["doors"], m.doors);
  EXPECT_DOUBLE_EQ(j["best"]["f1"].get<double>(), m.best.f1);
  EXPECT_EQ(j["curve"].size(), m.curve.size());
  fs::remove(summary);
}

}  // namespace
}  // namespace lintel
