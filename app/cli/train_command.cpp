// `lintel --no-gui train`: the candidate scorer trained on a labelled set (door_model_train.h);
// writes the model, a config that carries it (the run's config with "door_model"), and a
// report; with --split or --leave-out, judged before and after on items it never saw.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/labelled_input.h"
#include "app/cli/progress.h"
#include "app/cli/report_dir.h"
#include "core/detect/door_model.h"
#include "core/tune/door_model_train.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

namespace lintel {
namespace fs = std::filesystem;

namespace {

// --ignore-features by name into *ignored; false (said) for a name that is no measurement.
bool IgnoredFeatures(const std::vector<std::string>& names, std::vector<int>* ignored) {
  for (const std::string& name : names) {
    // "camera": every measurement of where the door sits in the image and how bright it is,
    // which follow the camera's height, pitch and the building's light, not the door.
    if (name == "camera") {
      for (const int f : {kHeightShare, kWidthShare, kTopRow, kBottomRow, kCentreColumn,
                          kAboveHorizon, kAtBorder, kLeafLevel})
        ignored->push_back(f);
      continue;
    }
    int found = -1;
    for (int f = 0; f < kDoorFeatureCount; ++f)
      if (name == DoorFeatureName(f)) found = f;
    if (found < 0) {
      std::cerr << "lintel: --ignore-features: no measurement named '" << name
                << "' (door_model.json lists them; or camera)\n";
      return false;
    }
    ignored->push_back(found);
  }
  return true;
}

// The model with its threshold, with progress; a signal cancels it (*cancel set).
std::optional<DoorModel> Train(const LabelledSet& set, const Config& config,
                               const std::vector<int>& items, const tune::TrainOptions& t,
                               bool show, std::atomic<bool>* cancel, tune::TrainingSamples* samples,
                               std::string* error) {
  Progress progress(int(items.size()), show, "items measured");
  WorkControl control;
  control.cancel = cancel;
  control.progress = [&](int done, int) {
    if (InterruptRequested()) *cancel = true;
    progress.Update(done);
  };
  auto model = tune::TrainWithThreshold(set, config.detector, items, t, samples, error, control);
  progress.Finish(int(items.size()));
  return model;
}

// The model, the config that carries it, the report and what was judged, into `dir`.
int WriteTrained(const fs::path& dir, const Config& trained, const std::string& report,
                 const nlohmann::json& judged) {
  std::vector<ReportFile> files = {{"door_model.json", trained.detector.score.model->ToJson()},
                                   {"trained.json", ConfigToJson(trained)},
                                   {"report.md", report}};
  if (!judged.is_null()) files.push_back({"judged.json", JsonText(judged, 2) + "\n"});
  const std::string d = dir.string();
  return WriteReportDir(dir, files, report,
                        "Wrote " + (dir / "trained.json").string() + " (--config it), " + d +
                            "/door_model.json and " + d + "/report.md");
}

}  // namespace

int RunTrain(const TrainArgs& o, const Config& config) {
  InstallInterruptHandlers();
  std::string error;
  const std::optional<LabelledSet> set = LoadLabelledInput(o, o, o, &error);
  const auto chosen = set ? ChooseItems(o, o, *set, &error) : std::nullopt;
  if (!set || !chosen) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  for (const std::string& p : set->problems) std::cerr << "lintel: " << p << "\n";

  tune::TrainOptions t;
  t.trees = o.trees;
  t.depth = o.depth;
  t.seed = o.seed;
  if (!IgnoredFeatures(o.ignored, &t.ignored)) return kExitUsage;
  t.rules = {o.min_iou, o.hard_negative_iou};
  if (!o.own_building.empty())
    for (size_t g = 0; g < set->groups.size(); ++g)
      if (set->groups[g] == o.own_building) t.heavy_group = int(g);
  std::fprintf(stderr, "lintel: training on %zu of %s\n", chosen->train.size(),
               set->Description().c_str());
  std::atomic<bool> cancel{false};
  tune::TrainingSamples samples;
  std::optional<DoorModel> model =
      Train(*set, config, chosen->train, t, !o.quiet, &cancel, &samples, &error);
  if (cancel || InterruptRequested()) {
    std::cerr << "lintel: training interrupted; nothing written\n";
    return kExitInterrupted;
  }
  if (!model) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  std::fprintf(stderr, "lintel: %d door and %d background candidates (%d loose ones unused)\n",
               samples.doors, samples.background, samples.skipped);
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d", std::gmtime(&now));
  model->trained = {{"set", Utf8Safe(set->Description())},
                    {"items", chosen->train.size()},
                    {"doors", samples.doors},
                    {"background", samples.background},
                    {"trees", t.trees},
                    {"depth", t.depth},
                    {"ignored", o.ignored},
                    {"date", date}};
  Config trained = config;
  trained.detector.score.model = std::make_shared<const DoorModel>(*model);
  trained.detector.score.min = 0;  // the model's threshold decides
  const double threshold = model->threshold;

  std::string report = "# Candidate scorer trained\n\n" + std::to_string(model->trees.size()) +
                       " trees of depth " + std::to_string(t.depth) + " on " +
                       std::to_string(chosen->train.size()) + " items of " + set->Description() +
                       ": " + std::to_string(samples.doors) + " door and " +
                       std::to_string(samples.background) + " background candidates. Threshold " +
                       std::to_string(threshold) +
                       " (the best F1 on scores of items a model trained without them gave).\n";
  nlohmann::json judged;
  if (!chosen->judge.empty())
    report += JudgedTable(*set, chosen->judge, config.detector, trained.detector, t.rules, &judged);

  return WriteTrained(o.report_dir, trained, report, judged);
}

}  // namespace lintel
