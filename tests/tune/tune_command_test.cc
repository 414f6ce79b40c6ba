// `lintel --no-gui tune` end to end: the outputs are written and usable, bad keys are
// refused before any work, and eval --summary agrees with the set metrics.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "core/config/config.h"
#include "core/metrics/set_metrics.h"
#include "core/params/param_table.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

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
  const test::TempDir tmp("tune");
  const fs::path dir = tmp.path() / "report";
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
  const test::TempDir tmp("summary");
  const fs::path summary = tmp.path() / "summary.json";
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
}

// A video through FFmpeg of a door walking right, labelled on every frame.
fs::path DoorVideoWithLabels(const fs::path& dir, int frames) {
  fs::create_directories(dir);
  cv::VideoWriter w((dir / "walk.avi").string(), cv::CAP_FFMPEG,
                    cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(640, 480));
  std::ofstream labels(dir / "labels.jsonl");
  for (int i = 0; i < frames; ++i) {
    const int x0 = 120 + 12 * i, x1 = x0 + 190;
    w.write(test::DrawDoor(x0, x1).frame);
    labels << "{\"frame\": " << i << ", \"doors\": [{\"bbox\": [" << x0 << ", 90, " << x1
           << ", 440], \"visible\": \"full\", \"near\": \"yes\"}]}\n";
  }
  return dir / "labels.jsonl";
}

TEST(TuneCommand, OnAVideoLabelsFileItTunesJudgesTheRestAndItsConfigLoads) {
  const test::TempDir tmp("tune_video");
  const fs::path& dir = tmp.path();
  const fs::path labels = DoorVideoWithLabels(dir, 12);
  const Outcome r =
      Lintel("tune --source " + (dir / "walk.avi").string() + " --labels " + labels.string() +
             " --frames 0-11 --split 0.5 --folds 2 --budget 6 "
             "--quiet --report-dir " +
             (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("tuning on"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("walk.avi: 6 frames"), std::string::npos) << r.out;  // the first half
  EXPECT_NE(r.out.find("## Judged on 6 items never searched or trained on"), std::string::npos)
      << r.out;
  const Outcome dump =
      Lintel("--config " + (dir / "out" / "tuned.json").string() + " --dump-config");
  EXPECT_EQ(dump.code, 0) << dump.out;
}

TEST(TrainCommand, TrainsAScorerOnASimSceneWhoseConfigTheRunnerUses) {
  const test::TempDir tmp("train");
  const fs::path dir = tmp.path() / "report";
  Outcome r = Lintel(
      "train --source sim:corridor --stride 5 --split 0.5 --trees 30 --quiet "
      "--report-dir " +
      dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto judged = nlohmann::json::parse(Read(dir / "judged.json"));
  ASSERT_EQ(judged.size(), 1u);
  EXPECT_GT(judged[0]["after"]["recall"].get<double>(), 0.6) << judged.dump();
  const ConfigLoad load = LoadConfigFile((dir / "trained.json").string(), Config{});
  ASSERT_TRUE(load.config) << load.errors.at(0);
  ASSERT_TRUE(load.config->detector.score.model);
  // The runner with that config proposes the scorer's candidates.
  r = Lintel("--config " + (dir / "trained.json").string() +
             " --source sim:corridor --max-frames 30 --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"cue\":\"pair\""), std::string::npos) << r.out.substr(0, 2000);
  // Nothing to judge on, or a building the set does not hold: refused, nothing written.
  r = Lintel("train --source sim:corridor --stride 5 --leave-out nowhere --report-dir " +
             (dir / "x").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("--leave-out names a building of a --suite"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x"));
}

}  // namespace
}  // namespace lintel
