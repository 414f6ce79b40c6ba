// Automatic parameter search with k-fold cross-validation. The objective is F1 (detections
// matched at EvalRules::min_iou) at the config's score threshold, or with tune_threshold at
// the best threshold on the items searched, which the tuned config then carries as
// score.min; held-out items are always judged at the threshold the config carries. Each
// fold's search starts from the base params; the final config is searched on all items.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/metrics/set_metrics.h"

namespace lintel::tune {

// The booleans and enums that switch a cue on or off: the doorway-leaf cue, its horizon rule,
// jambs at the image border, and the lintel-coverage match (against the thesis's first match).
std::vector<std::string> CueSwitches();

struct TuneOptions {
  std::vector<std::string> keys;  // searched; empty: TunableKeys(base, tune_threshold)
  int folds = 5;                  // k (>= 2); 1 skips cross-validation
  int evaluations = 200;          // per search (k folds + the final one)
  double seconds = 0;             // time budget for the whole tuning, 0 = none
  double sigma = 0.08;            // initial step, as a fraction of each parameter's range
  unsigned seed = 1;
  // Also choose score.min (and a trained scorer's own threshold, which filters the same
  // scores): the objective becomes F1 at the best threshold on the items searched. Off by
  // default: on a hundred images the chosen threshold overfits.
  bool tune_threshold = false;
  // A change is kept only if, on each quarter of the search's items (one of them held back
  // from the search), F1 drops by at most max_quarter_loss, and the quarters' F1 rise by
  // more than min_gain in sum. On a hundred images any loss allowed here shows up as a
  // worse held-out fold.
  double max_quarter_loss = 0;
  // Booleans and enums that switch a cue on or off (CueSwitches()), each tried flipped (an
  // enum at each other value) on the best configuration a search found and on the base, and
  // kept under the same quarter rule.
  std::vector<std::string> switches = CueSwitches();
  // Called with every configuration just before it is evaluated (from the searching thread).
  std::function<void(const DetectorParams&)> on_evaluate;
  double min_gain = 0.02;
  EvalRules rules;
};

// Numeric detector parameters that the base's methods actually use (no enums, no bools, no
// laser or loop parameters): the image geometry, the edge, segment, merge and match stages,
// and the doorway-leaf cue when it is on. The score's weights only rank candidates, so they
// are searched only `with_score` (with the threshold); score.min itself is set from the
// curve. Every configuration the search evaluates or returns passes Validate().
std::vector<std::string> TunableKeys(const DetectorParams& base, bool with_score = false);

// Item indices of each fold: images shuffled by seed and dealt round robin; sim frames in
// contiguous blocks (neighbouring frames are nearly the same picture).
std::vector<std::vector<int>> MakeFolds(const LabelledSet& set, int folds, unsigned seed);
// The same for `count` items of a set of `kind`.
std::vector<std::vector<int>> MakeFolds(LabelledSet::Kind kind, int count, int folds,
                                        unsigned seed);

struct Evaluation {
  int search = 0;        // fold number, or folds for the final search
  int index = 0;         // within its search
  double objective = 0;  // best F1 on the search's items
  double threshold = 0;
  bool refused = false;  // the configuration broke a cross-parameter rule: not evaluated
  double reach = 0;      // the farthest any parameter was from the base, share of its range
};

struct FoldResult {
  int fold = 0;
  int train_items = 0, test_items = 0;
  double base_train = 0, tuned_train = 0;  // objective (best-threshold F1) on training items
  // On the held-out items, F1 at each config's own threshold: the base as it is, the base
  // with only its threshold chosen on the training items, and the tuned config.
  double base_test = 0, base_threshold_test = 0, tuned_test = 0;
  SetMetrics base_test_metrics, tuned_test_metrics;  // at those thresholds
};

struct TuneProgress {
  int search = 0, searches = 0;     // which search is running (folds, then the final one)
  int evaluations = 0, budget = 0;  // in this search
  double best = 0;                  // its best objective so far
};

struct TuneResult {
  std::vector<std::string> keys;
  std::vector<std::string> switches;  // cue switches tried
  int doors = 0;  // to be found in the whole set (what a quarter of it can show)
  std::vector<FoldResult> folds;
  DetectorParams tuned;  // searched on all items, score.min set
  // With tune_threshold and a trained scorer: its threshold was searched with score.min (the
  // tuned model carries the chosen one).
  bool model_threshold_searched = false;
  double base_all = 0, tuned_all = 0;
  std::vector<Evaluation> history;
  bool cancelled = false;
  double seconds = 0;
  double MeanBaseTest() const;
  double MeanTunedTest() const;
};

TuneResult Tune(const LabelledSet& set, const DetectorParams& base, const TuneOptions& options,
                const std::function<void(const TuneProgress&)>& progress = {},
                const std::atomic<bool>* cancel = nullptr);

}  // namespace lintel::tune
