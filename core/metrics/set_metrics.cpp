// Per-item scoring, totals and the precision-recall curve.
#include "core/metrics/set_metrics.h"

#include <algorithm>
#include <numeric>
#include <opencv2/core/utility.hpp>

#include "core/eval/sim_eval.h"

namespace lintel {

double F1Of(int tp, int fp, int doors) {
  const int denom = 2 * tp + fp + (doors - tp);
  return denom > 0 ? 2.0 * tp / denom : 0.0;
}

double SetMetrics::F1() const { return F1Of(true_positives, false_positives, doors); }

ItemOutcome ScoreItem(const LabelledItem& item, const std::vector<cv::Rect2f>& boxes,
                      const std::vector<float>& scores, const EvalRules& rules) {
  ItemOutcome out;
  out.detections.resize(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    out.detections[i].box = boxes[i];
    out.detections[i].score = i < scores.size() ? scores[i] : 0.f;
  }
  if (item.video) {
    const VideoFrameScore s =
        ScoreVideoFrame(boxes, *item.video, rules.min_iou, rules.hard_negative_iou);
    out.doors = s.required;
    out.missed = s.missed;
    for (size_t i = 0; i < boxes.size(); ++i) {
      DetectionOutcome& d = out.detections[i];
      const int door = s.detection_door[i];
      if (door >= 0) {
        d.match = door;
        // A match on a far or partly visible door: neither found nor false.
        if (item.video->doors[size_t(door)].Required())
          d.true_positive = true;
        else
          d.counted = false;
        continue;
      }
      const int x = s.detection_distractor[i];
      d.hard_negative = x >= 0;
      d.false_kind = x >= 0 ? item.video->distractors[size_t(x)].type : "background";
    }
    return out;
  }
  if (item.truth) {
    const SimScoreRules sim_rules{rules.min_iou, rules.hard_negative_iou};
    const SimFrameScore s = ScoreSimFrame(boxes, *item.truth, sim_rules);
    out.doors = s.required;
    out.missed = s.missed;
    for (size_t i = 0; i < boxes.size(); ++i) {
      DetectionOutcome& d = out.detections[i];
      d.match = s.detection_object[i];
      if (d.match < 0) continue;
      const sim::ObjectTruth& o = item.truth->objects[static_cast<size_t>(d.match)];
      if (o.kind == sim::ObjectKind::kTrap) {
        d.hard_negative = true;
        d.match = -1;
      } else if (Required(o, sim_rules)) {
        d.true_positive = true;
      } else {
        d.counted = false;  // a partly visible doorway or a junction: neither found nor false
      }
    }
    return out;
  }
  const ImageScore s = ScoreImage(boxes, item.labels, rules.min_iou, rules.hard_negative_iou);
  out.doors = s.doors;
  out.missed = s.missed;
  for (size_t i = 0; i < boxes.size(); ++i) {
    out.detections[i].match = s.detection_label[i];
    out.detections[i].true_positive = s.detection_label[i] >= 0;
    out.detections[i].hard_negative = s.detection_hard_negative[i];
  }
  return out;
}

ItemOutcome EvaluateItem(const LabelledItem& item, const DetectorParams& params,
                         const EvalRules& rules, FrameResult* result) {
  FrameResult r = DetectInWorking(item.working.clone(), item.frame_size, params);
  std::vector<float> scores;
  for (const DoorCandidate& d : r.doors) scores.push_back(d.score);
  ItemOutcome out = ScoreItem(item, DoorBoxesInSource(r, item.scale), scores, rules);
  if (result) *result = std::move(r);
  return out;
}

SetMetrics Summarise(std::vector<ItemOutcome> outcomes, std::vector<int> item_index) {
  SetMetrics m;
  struct Scored {
    float score;
    bool tp, hn;
  };
  std::vector<Scored> all;
  for (const ItemOutcome& o : outcomes) {
    ++m.items;
    m.doors += o.doors;
    for (const DetectionOutcome& d : o.detections) {
      if (!d.counted) {
        ++m.optional_matches;
        continue;
      }
      ++m.detections;
      m.true_positives += d.true_positive;
      m.false_positives += !d.true_positive;
      m.hard_negative_hits += d.hard_negative;
      if (!d.true_positive && !d.false_kind.empty()) ++m.false_positives_by_kind[d.false_kind];
      all.push_back({d.score, d.true_positive, d.hard_negative});
    }
  }
  // Each item's kept detections at a threshold are a prefix of its ranked list, and greedy
  // matching of a prefix is the prefix of the matching: so the curve is exact.
  std::stable_sort(all.begin(), all.end(),
                   [](const Scored& a, const Scored& b) { return a.score > b.score; });
  PrPoint p;
  for (size_t i = 0; i < all.size(); ++i) {
    p.true_positives += all[i].tp;
    p.false_positives += !all[i].tp;
    p.hard_negatives += all[i].hn;
    if (i + 1 < all.size() && all[i + 1].score == all[i].score) continue;  // ties go together
    p.threshold = all[i].score;
    p.recall = m.doors ? double(p.true_positives) / m.doors : 0.0;
    p.precision = double(p.true_positives) / (p.true_positives + p.false_positives);
    p.f1 = F1Of(p.true_positives, p.false_positives, m.doors);
    m.curve.push_back(p);
    if (p.f1 > m.best.f1) m.best = p;
  }
  if (m.curve.empty()) m.best = PrPoint{};
  m.outcomes = std::move(outcomes);
  m.item_index = std::move(item_index);
  return m;
}

SetMetrics EvaluateSet(const LabelledSet& set, const DetectorParams& params, const EvalRules& rules,
                       const std::vector<int>* subset, const WorkControl& control) {
  std::vector<int> index;
  if (subset) {
    index = *subset;
  } else {
    index.resize(set.items.size());
    std::iota(index.begin(), index.end(), 0);
  }
  const int n = static_cast<int>(index.size());
  std::vector<ItemOutcome> outcomes(index.size());
  std::vector<char> done(index.size(), 0);
  std::atomic<int> finished{0};
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      if (control.Cancelled()) return;
      outcomes[static_cast<size_t>(i)] = EvaluateItem(
          set.items[static_cast<size_t>(index[static_cast<size_t>(i)])], params, rules);
      done[static_cast<size_t>(i)] = 1;
      const int k = ++finished;
      if (control.progress) control.progress(k, n);
    }
  });
  if (finished.load() == n) return Summarise(std::move(outcomes), std::move(index));
  std::vector<ItemOutcome> partial;
  std::vector<int> partial_index;
  for (size_t i = 0; i < index.size(); ++i) {
    if (!done[i]) continue;
    partial.push_back(std::move(outcomes[i]));
    partial_index.push_back(index[i]);
  }
  SetMetrics m = Summarise(std::move(partial), std::move(partial_index));
  m.complete = false;
  return m;
}

std::vector<SetMetrics> GroupMetrics(const LabelledSet& set, const SetMetrics& m) {
  const size_t groups = std::max<size_t>(1, set.groups.size());
  std::vector<std::vector<ItemOutcome>> outcomes(groups);
  std::vector<std::vector<int>> index(groups);
  for (size_t i = 0; i < m.outcomes.size(); ++i) {
    const int item = m.item_index[i];
    const size_t g = std::min(groups - 1, size_t(std::max(0, set.items[size_t(item)].group)));
    outcomes[g].push_back(m.outcomes[i]);
    index[g].push_back(item);
  }
  std::vector<SetMetrics> out;
  for (size_t g = 0; g < groups; ++g)
    out.push_back(Summarise(std::move(outcomes[g]), std::move(index[g])));
  return out;
}

nlohmann::json MetricsJson(const SetMetrics& m) {
  nlohmann::json curve = nlohmann::json::array();
  for (const PrPoint& p : m.curve) curve.push_back({p.threshold, p.recall, p.precision});
  nlohmann::json by_kind = nlohmann::json::object();
  for (const auto& [kind, n] : m.false_positives_by_kind) by_kind[kind] = n;
  return {{"items", m.items},
          {"false_positives_by_kind", by_kind},
          {"doors", m.doors},
          {"detections", m.detections},
          {"true_positives", m.true_positives},
          {"false_positives", m.false_positives},
          {"hard_negative_hits", m.hard_negative_hits},
          {"optional_matches", m.optional_matches},
          {"recall", m.Recall()},
          {"precision", m.Precision()},
          {"f1", m.F1()},
          {"false_positives_per_item", m.FalsePositivesPerItem()},
          {"best",
           {{"threshold", m.best.threshold},
            {"recall", m.best.recall},
            {"precision", m.best.precision},
            {"f1", m.best.f1}}},
          {"curve", curve}};
}

}  // namespace lintel
