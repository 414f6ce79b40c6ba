// Detection quality over a whole labelled set, with the precision-recall curve over the
// score threshold. `eval`, the GUI's metrics panel and the tuner all count through
// ScoreItem and Summarise, so their numbers agree by construction.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/detect/pipeline.h"
#include "core/metrics/labelled_set.h"

namespace lintel {

struct EvalRules {
  double min_iou = 0.3;            // a detection matches a door at this IoU
  double hard_negative_iou = 0.1;  // an unmatched detection this close to a cabinet / trap
};

struct DetectionOutcome {
  cv::Rect2f box;  // source px
  float score = 0;
  int match = -1;       // label (images) or truth object (sim) it matched; -1 none
  bool counted = true;  // false: matched a doorway that need not be found (sim), not scored
  bool true_positive = false;
  bool hard_negative = false;  // a false positive on a cabinet / fridge box or a sim trap
  std::string false_kind;  // video sets, a false positive: its distractor's type, or "background"
};

struct ItemOutcome {
  int doors = 0;                             // that must be found
  std::vector<DetectionOutcome> detections;  // best first
  std::vector<int> missed;                   // labels / truth objects not found
};

// Scores one item's detections (boxes in source px, best first, with their scores).
ItemOutcome ScoreItem(const LabelledItem& item, const std::vector<cv::Rect2f>& boxes,
                      const std::vector<float>& scores, const EvalRules& rules);
// Runs the detector on the item and scores it.
ItemOutcome EvaluateItem(const LabelledItem& item, const DetectorParams& params,
                         const EvalRules& rules, FrameResult* result = nullptr);

// One point of the curve: keeping detections with score >= threshold.
struct PrPoint {
  double threshold = 0;
  int true_positives = 0, false_positives = 0, hard_negatives = 0;
  double recall = 0, precision = 0, f1 = 0;
};

// F1 of `tp` true and `fp` false positives against `doors` to be found (0 when there is nothing).
double F1Of(int tp, int fp, int doors);

struct SetMetrics {
  int items = 0, doors = 0, detections = 0;  // detections counted (sim optional ones aside)
  int true_positives = 0, false_positives = 0, hard_negative_hits = 0, optional_matches = 0;
  double Recall() const { return doors ? double(true_positives) / doors : 0.0; }
  double Precision() const { return detections ? double(true_positives) / detections : 0.0; }
  double F1() const;
  double FalsePositivesPerItem() const { return items ? double(false_positives) / items : 0.0; }
  std::vector<PrPoint> curve;         // thresholds descending; the last point keeps everything
  PrPoint best;                       // highest F1 on the curve (the highest threshold on ties)
  std::vector<ItemOutcome> outcomes;  // per item evaluated, in item order
  std::vector<int> item_index;        // the set's item index of each outcome
  bool complete = true;               // false when cancelled part way
  std::map<std::string, int> false_positives_by_kind;  // video sets: per distractor type
};

// The totals and the curve of already scored items.
SetMetrics Summarise(std::vector<ItemOutcome> outcomes, std::vector<int> item_index);

// Evaluates `params` on the set (or on the items in `subset`), items in parallel. When
// cancelled, returns what was done with complete = false.
SetMetrics EvaluateSet(const LabelledSet& set, const DetectorParams& params, const EvalRules& rules,
                       const std::vector<int>* subset = nullptr, const WorkControl& control = {});

// The metrics of each group (building) of a set made from a suite, from those of the whole
// set; one entry per group, in the set's order.
std::vector<SetMetrics> GroupMetrics(const LabelledSet& set, const SetMetrics& metrics);

// {"items", "doors", "detections", "true_positives", "false_positives", "hard_negative_hits",
//  "optional_matches", "recall", "precision", "f1", "false_positives_per_item",
//  "best": {"threshold", "recall", "precision", "f1"}, "curve": [[threshold, recall,
//  precision], ...]}. `eval --summary` writes this; the GUI test reads it.
nlohmann::json MetricsJson(const SetMetrics& metrics);

}  // namespace lintel
