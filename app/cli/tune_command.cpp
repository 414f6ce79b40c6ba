// `lintel --no-gui tune`: CMA-ES parameter search with k-fold cross-validation (folds by
// building on a suite) on any labelled set; with --split or --leave-out, judged before and
// after on items the search never saw.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/labelled_input.h"
#include "app/cli/progress.h"
#include "app/cli/report_dir.h"
#include "core/params/param_table.h"
#include "core/tune/tune_report.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

namespace lintel {
namespace fs = std::filesystem;

namespace {

// False (said) when a --tune-keys name is not a numeric parameter.
bool NumericKeys(const std::vector<std::string>& keys) {
  for (const std::string& k : keys) {
    const ParamSpec* spec = FindParam(k);
    if (!spec || spec->type == ParamType::kEnum || spec->type == ParamType::kBool) {
      std::cerr << "lintel: --tune-keys: '" << k << "' is not a numeric parameter"
                << (spec ? "" : " (did you mean " + SuggestKey(k) + "?)") << "\n";
      return false;
    }
  }
  return true;
}

// The tuned config, the report, the search's history and its plot, into `dir`.
int WriteTuned(const fs::path& dir, const Config& tuned, const tune::TuneResult& r,
               const std::string& report) {
  std::string history_text;
  for (const tune::Evaluation& e : r.history) {
    const nlohmann::json h = {{"search", e.search},
                              {"index", e.index},
                              {"objective", e.objective},
                              {"threshold", e.threshold}};
    history_text += JsonText(h) + "\n";
  }
  std::vector<uchar> png;
  cv::imencode(".png", tune::PlotSearch(r), png);
  const std::string d = dir.string();
  return WriteReportDir(
      dir,
      {{"tuned.json", ConfigToJson(tuned)},
       {"report.md", report},
       {"search.jsonl", history_text},
       {"search.png", std::string(reinterpret_cast<const char*>(png.data()), png.size())}},
      report,
      "Wrote " + (dir / "tuned.json").string() + ", " + d + "/report.md, " + d +
          "/search.png and " + d + "/search.jsonl");
}

}  // namespace

int RunTune(const TuneArgs& o, const Config& config) {
  InstallInterruptHandlers();
  tune::TuneOptions t;
  t.folds = o.folds;
  t.evaluations = o.budget;
  t.seconds = o.seconds;
  t.seed = o.seed;
  t.rules = {o.min_iou, o.hard_negative_iou};
  t.keys = o.keys;
  t.tune_threshold = o.tune_threshold;
  // Keys are checked before the set is loaded: a typo should not cost the load.
  if (!NumericKeys(t.keys)) return kExitUsage;
  std::string error;
  const std::optional<LabelledSet> all = LoadLabelledInput(o, o, o, &error);
  const auto chosen = all ? ChooseItems(o, o, *all, &error) : std::nullopt;
  if (!all || !chosen) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  // With --split or --leave-out the search sees only the items it may use.
  const std::optional<LabelledSet> set = chosen->judge.empty() ? all : SubSet(*all, chosen->train);
  for (const std::string& p : set->problems) std::cerr << "lintel: " << p << "\n";
  const int searches = (set->groups.size() >= 2 ? int(set->groups.size())
                        : t.folds >= 2          ? t.folds
                                                : 0) +
                       1;
  std::fprintf(stderr, "lintel: tuning on %s; %d searches of %d evaluations\n",
               set->Description().c_str(), searches, t.evaluations);
  Progress progress(searches * t.evaluations, !o.quiet, "evaluations");
  std::atomic<bool> cancel{false};
  const tune::TuneResult r = tune::Tune(
      *set, config.detector, t,
      [&](const tune::TuneProgress& p) {
        if (InterruptRequested()) cancel = true;
        char note[96];
        std::snprintf(note, sizeof(note), "%s %d/%d, best %.3f",
                      p.search + 1 < p.searches ? "fold" : "final", p.search + 1, p.searches,
                      p.best);
        progress.SetNote(note);
        progress.Update(p.search * t.evaluations + p.evaluations);
      },
      &cancel);
  progress.Finish(static_cast<int>(r.history.size()));
  if (r.cancelled) {
    std::cerr << "lintel: tuning interrupted; nothing written\n";
    return kExitInterrupted;
  }

  Config tuned = config;
  tuned.detector = r.tuned;
  std::string report = tune::ReportMarkdown(r, config.detector, set->Description(), t);
  if (!chosen->judge.empty())
    report += JudgedTable(*all, chosen->judge, config.detector, r.tuned, t.rules);
  return WriteTuned(o.report_dir, tuned, r, report);
}

}  // namespace lintel
