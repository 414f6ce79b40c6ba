// Candidate examples from a labelled set, and OpenCV's Gentle AdaBoost made into the model
// file's trees.
#include "core/tune/door_model_train.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <opencv2/core/utility.hpp>
#include <opencv2/ml.hpp>
#include <random>

#include "core/detect/door_features.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"

namespace lintel::tune {
namespace {

struct ItemSamples {
  std::vector<DoorFeatures> features;
  std::vector<int> labels;
  std::vector<float> weights;
  int skipped = 0;
};

// One candidate box (source px) scored alone against the item's labels: 1 door, 0
// background, -1 not an example.
int LabelOf(const LabelledItem& item, const cv::Rect2f& box, const TrainOptions& o) {
  const std::vector<cv::Rect2f> boxes{box};
  const std::vector<float> scores{1.f};
  const ItemOutcome tight =
      ScoreItem(item, boxes, scores, {o.positive_iou, o.rules.hard_negative_iou});
  if (!tight.detections.empty() && tight.detections[0].true_positive) return 1;
  const ItemOutcome loose = ScoreItem(item, boxes, scores, o.rules);
  if (loose.detections.empty()) return -1;
  const DetectionOutcome& d = loose.detections[0];
  return d.true_positive || !d.counted ? -1 : 0;
}

ItemSamples SamplesOf(const LabelledItem& item, const DetectorParams& params, const TrainOptions& o,
                      float item_weight, unsigned seed) {
  const FrameResult r = DetectInWorking(item.working.clone(), item.frame_size, params);
  const MeasuredCandidates c = ModelCandidates(r, params);
  const double kx = r.working_to_frame * item.scale.x, ky = r.working_to_frame * item.scale.y;
  ItemSamples out;
  std::vector<size_t> negatives;
  std::vector<int> label(c.doors.size(), -1);
  for (size_t i = 0; i < c.doors.size(); ++i) {
    const cv::Rect2f& b = c.doors[i].bbox;
    label[i] = LabelOf(
        item,
        cv::Rect2f(float(b.x * kx), float(b.y * ky), float(b.width * kx), float(b.height * ky)), o);
    if (label[i] < 0) ++out.skipped;
    if (label[i] == 0) negatives.push_back(i);
  }
  // Background candidates are many and alike: a seeded sample, each weighted for those left.
  std::mt19937 rng(seed);
  std::shuffle(negatives.begin(), negatives.end(), rng);
  const size_t keep = std::min(negatives.size(), size_t(std::max(1, o.max_negatives_per_item)));
  const float negative_weight = keep ? float(negatives.size()) / float(keep) : 1.f;
  for (size_t i = 0; i < c.doors.size(); ++i) {
    if (label[i] != 1) continue;
    out.features.push_back(c.features[i]);
    out.labels.push_back(1);
    out.weights.push_back(item_weight);
  }
  for (size_t k = 0; k < keep; ++k) {
    out.features.push_back(c.features[negatives[k]]);
    out.labels.push_back(0);
    out.weights.push_back(item_weight * negative_weight);
  }
  return out;
}

// One tree of the boosted model, from OpenCV's node and split arrays, re-indexed from its root.
// OpenCV sends x to the left when x <= c (the other way when the split is inversed); the model
// file's rule is x < split, so the split is the next float above c.
std::vector<DoorModel::Node> ConvertTree(const cv::ml::DTrees& trees, int root) {
  const auto& nodes = trees.getNodes();
  const auto& splits = trees.getSplits();
  std::vector<DoorModel::Node> out;
  struct Pending {
    int cv_node, parent;
    bool left;
  };
  std::vector<Pending> todo{{root, -1, false}};
  while (!todo.empty()) {
    const Pending p = todo.back();
    todo.pop_back();
    const cv::ml::DTrees::Node& n = nodes[size_t(p.cv_node)];
    const int index = int(out.size());
    if (p.parent >= 0) (p.left ? out[size_t(p.parent)].left : out[size_t(p.parent)].right) = index;
    DoorModel::Node node;
    node.value = float(n.value);
    if (n.split >= 0 && n.left >= 0 && n.right >= 0) {
      const cv::ml::DTrees::Split& s = splits[size_t(n.split)];
      node.feature = s.varIdx;
      node.split = std::nextafter(s.c, std::numeric_limits<float>::infinity());
      const int below = s.inversed ? n.right : n.left;  // where x <= c goes
      const int above = s.inversed ? n.left : n.right;
      out.push_back(node);
      todo.push_back({above, index, false});
      todo.push_back({below, index, true});
    } else {
      out.push_back(node);
    }
  }
  return out;
}

}  // namespace

TrainingSamples CollectSamples(const LabelledSet& set, const DetectorParams& params,
                               const std::vector<int>& items, const TrainOptions& options,
                               const WorkControl& control) {
  DetectorParams p = params;
  p.score.model = MeasureOnlyModel();
  // Each building weighs alike in all (a thousand photos of one must not drown eighty frames
  // of another), the user's own building heavy_weight times more.
  std::map<int, int> per_group;
  for (int i : items) ++per_group[set.items[size_t(i)].group];
  auto weight_of = [&](const LabelledItem& item) {
    const double share =
        double(items.size()) / double(per_group.size()) / double(per_group[item.group]);
    return float(share * (item.group == options.heavy_group ? options.heavy_weight : 1.0));
  };
  std::vector<ItemSamples> per_item(items.size());
  std::atomic<int> done{0};
  cv::parallel_for_(cv::Range(0, int(items.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      if (control.Cancelled()) return;
      const LabelledItem& item = set.items[size_t(items[size_t(i)])];
      per_item[size_t(i)] = SamplesOf(item, p, options, weight_of(item),
                                      options.seed * 7919u + unsigned(items[size_t(i)]));
      const int k = ++done;
      if (control.progress) control.progress(k, int(items.size()));
    }
  });
  TrainingSamples s;
  size_t rows = 0;
  for (const ItemSamples& it : per_item) rows += it.labels.size();
  s.features.create(int(rows), kDoorFeatureCount, CV_32F);
  s.labels.create(int(rows), 1, CV_32S);
  s.weights.create(int(rows), 1, CV_32F);
  int row = 0;
  for (const ItemSamples& it : per_item) {
    s.skipped += it.skipped;
    for (size_t k = 0; k < it.labels.size(); ++k, ++row) {
      std::copy(it.features[k].begin(), it.features[k].end(), s.features.ptr<float>(row));
      s.labels.at<int>(row) = it.labels[k];
      s.weights.at<float>(row) = it.weights[k];
      (it.labels[k] ? s.doors : s.background) += 1;
    }
  }
  return s;
}

std::optional<DoorModel> TrainDoorModel(const TrainingSamples& samples, const TrainOptions& options,
                                        std::string* error) {
  if (samples.doors < 5 || samples.background < 5) {
    *error = "too few examples to train on: " + std::to_string(samples.doors) +
             " door candidates and " + std::to_string(samples.background) +
             " background ones (at least 5 of each; label more frames)";
    return std::nullopt;
  }
  // The two kinds weigh alike in total, so the trees look at doors as hard as at background.
  cv::Mat weights = samples.weights.clone();
  double door_sum = 0, background_sum = 0;
  for (int i = 0; i < weights.rows; ++i)
    (samples.labels.at<int>(i) ? door_sum : background_sum) += weights.at<float>(i);
  for (int i = 0; i < weights.rows; ++i)
    if (samples.labels.at<int>(i)) weights.at<float>(i) *= float(background_sum / door_sum);
  cv::Mat var_type(kDoorFeatureCount + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<uchar>(kDoorFeatureCount) = cv::ml::VAR_CATEGORICAL;
  // An ignored measurement is made constant: no split on it gains anything, so no tree uses it.
  cv::Mat features = samples.features;
  if (!options.ignored.empty()) {
    features = samples.features.clone();
    for (const int f : options.ignored) features.col(f).setTo(0);
  }
  const auto data = cv::ml::TrainData::create(features, cv::ml::ROW_SAMPLE, samples.labels,
                                              cv::noArray(), cv::noArray(), weights, var_type);
  cv::Ptr<cv::ml::Boost> boost = cv::ml::Boost::create();
  boost->setBoostType(cv::ml::Boost::GENTLE);
  boost->setWeakCount(options.trees);
  boost->setMaxDepth(options.depth);
  boost->setWeightTrimRate(0);  // every example in every round: the result does not depend on it
  boost->setUseSurrogates(false);
  boost->setMinSampleCount(10);
  boost->setCVFolds(0);
  cv::setRNGSeed(int(options.seed));
  if (!boost->train(data)) {
    *error = "the boosting did not train";
    return std::nullopt;
  }
  return ModelFromBoost(*boost);
}

DoorModel ModelFromBoost(const cv::ml::Boost& boost) {
  DoorModel m;
  m.scale = 2;  // Gentle AdaBoost's sum estimates half the log-odds
  m.threshold = 0.5;
  for (int root : boost.getRoots()) m.trees.push_back(ConvertTree(boost, root));
  return m;
}

namespace {
// The threshold of the best mean F1 over the buildings (of one building: its F1) in scored
// outcomes. A detection's match does not depend on those scored below it, so each threshold's
// counts are read off the outcomes.
double BestThreshold(const LabelledSet& set, const std::vector<const SetMetrics*>& scored) {
  const size_t groups = std::max<size_t>(1, set.groups.size());
  std::vector<int> doors(groups, 0);
  struct Scored {
    float score;
    size_t group;
    bool hit;
  };
  std::vector<Scored> all;
  for (const SetMetrics* m : scored)
    for (size_t k = 0; k < m->outcomes.size(); ++k) {
      const size_t g =
          size_t(std::clamp(set.items[size_t(m->item_index[k])].group, 0, int(groups) - 1));
      doors[g] += m->outcomes[k].doors;
      for (const DetectionOutcome& d : m->outcomes[k].detections)
        if (d.counted) all.push_back({d.score, g, d.true_positive});
    }
  std::sort(all.begin(), all.end(),
            [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<int> tp(groups, 0), fp(groups, 0);
  double best = -1, best_threshold = 0.5;
  for (size_t k = 0; k < all.size(); ++k) {
    (all[k].hit ? tp : fp)[all[k].group] += 1;
    if (k + 1 < all.size() && all[k + 1].score == all[k].score) continue;
    double sum = 0;
    int n = 0;
    for (size_t g = 0; g < groups; ++g) {
      if (!doors[g]) continue;
      sum += F1Of(tp[g], fp[g], doors[g]);
      ++n;
    }
    const double f1 = n ? sum / n : 0;
    if (f1 > best) best = f1, best_threshold = all[k].score;
  }
  return best_threshold;
}
}  // namespace

std::optional<DoorModel> TrainWithThreshold(const LabelledSet& set, const DetectorParams& params,
                                            const std::vector<int>& items,
                                            const TrainOptions& options, TrainingSamples* samples,
                                            std::string* error, const WorkControl& control) {
  // Two halves of every building (its first and second half, in the set's order): each
  // half's model scores the other half, and the threshold is chosen on those scores, as the
  // final model will meet frames it never saw.
  std::map<int, int> seen, total;
  for (int i : items) ++total[set.items[size_t(i)].group];
  std::vector<int> half[2];
  for (int i : items) {
    const int g = set.items[size_t(i)].group;
    half[2 * seen[g]++ >= total[g] ? 1 : 0].push_back(i);
  }
  std::vector<SetMetrics> scored;
  for (int h = 0; h < 2 && !half[0].empty() && !half[1].empty(); ++h) {
    std::string why;
    const TrainingSamples part = CollectSamples(set, params, half[h], options);
    const auto m = TrainDoorModel(part, options, &why);
    if (!m) continue;  // too few examples in half: the final model's own scores decide
    auto model = std::make_shared<DoorModel>(*m);
    model->threshold = 0;
    DetectorParams p = params;
    p.score.model = model;
    p.score.min = 0;
    scored.push_back(EvaluateSet(set, p, options.rules, &half[1 - h]));
  }
  *samples = CollectSamples(set, params, items, options, control);
  if (control.Cancelled()) {
    *error = "cancelled";
    return std::nullopt;
  }
  auto model = TrainDoorModel(*samples, options, error);
  if (!model) return std::nullopt;
  if (scored.size() < 2) {
    auto in_sample = std::make_shared<DoorModel>(*model);
    in_sample->threshold = 0;
    DetectorParams p = params;
    p.score.model = in_sample;
    p.score.min = 0;
    scored.push_back(EvaluateSet(set, p, options.rules, &items));
  }
  std::vector<const SetMetrics*> all;
  for (const SetMetrics& m : scored) all.push_back(&m);
  model->threshold = BestThreshold(set, all);
  return model;
}

}  // namespace lintel::tune
