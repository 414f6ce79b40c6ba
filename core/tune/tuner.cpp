// CMA-ES over the parameter table's ranges, normalised to [0, 1] per parameter.
#include "core/tune/tuner.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "core/detect/door_model.h"
#include "core/params/param_table.h"
#include "core/tune/cmaes.h"

namespace lintel::tune {
namespace {

using Clock = std::chrono::steady_clock;

bool Used(std::string_view key, const DetectorParams& p) {
  const bool v_hough = p.vertical.extractor == Extractor::kHough;
  const bool h_hough = p.horizontal.extractor == Extractor::kHough;
  const bool coverage = p.match.method == MatchMethod::kCoverage;
  if (key == "vertical.hough_min_votes" || key == "vertical.max_x_drift") return v_hough;
  if (key == "vertical.max_tilt_deg") return !v_hough;
  if (key == "horizontal.hough_min_votes") return h_hough;
  if (key == "horizontal.roi_margin") return !p.vmerge.thesis_lowest_top;
  for (std::string_view k : {"match.min_lintel_coverage", "match.min_aspect", "match.max_aspect",
                             "match.min_jamb_ratio", "match.min_height"}) {
    if (key == k) return coverage;
  }
  if (key.rfind("leaf.", 0) == 0) {
    if (key == "leaf.horizon_margin") return p.leaf.enabled && p.leaf.spans_horizon;
    return p.leaf.enabled;
  }
  if (key == "geometry.max_gain") return p.geometry.gain_to_mean > 0;
  return true;
}

struct Space {
  std::vector<const ParamSpec*> specs;
  Eigen::VectorXd Normalise(const DetectorParams& p) const {
    Eigen::VectorXd y(static_cast<int>(specs.size()));
    for (size_t i = 0; i < specs.size(); ++i) {
      const ParamSpec& s = *specs[i];
      y[static_cast<int>(i)] = (s.get(p) - s.min) / (s.max - s.min);
    }
    return y;
  }
  DetectorParams Apply(const DetectorParams& base, const Eigen::VectorXd& y) const {
    DetectorParams p = base;
    for (size_t i = 0; i < specs.size(); ++i) {
      const ParamSpec& s = *specs[i];
      const double v = s.min + std::clamp(y[static_cast<int>(i)], 0.0, 1.0) * (s.max - s.min);
      s.set(p, v);
    }
    return p;
  }
};

struct Scored {
  double objective = 0, threshold = 0;
};

// F1 of evaluated items; for a set of several buildings, the mean of each building's F1 (of
// those with items here), so that a building of a thousand photos does not drown one of
// eighty corridor frames.
double SetF1(const LabelledSet& set, const SetMetrics& m) {
  if (set.groups.size() < 2) return m.F1();
  double sum = 0;
  int n = 0;
  for (const SetMetrics& g : GroupMetrics(set, m)) {
    if (g.items == 0 || g.doors == 0) continue;
    sum += g.F1();
    ++n;
  }
  return n ? sum / n : 0;
}

// F1 of `params` on `items`: at the best score threshold (score.min lifted so the whole
// curve is seen), or at the params' own threshold.
Scored Objective(const LabelledSet& set, DetectorParams params, const std::vector<int>& items,
                 const TuneOptions& o) {
  if (!o.tune_threshold || set.groups.size() >= 2) {
    const SetMetrics m = EvaluateSet(set, params, o.rules, &items);
    return {SetF1(set, m), params.score.min};
  }
  params.score.min = 0;
  const SetMetrics m = EvaluateSet(set, params, o.rules, &items);
  return {m.best.f1, m.best.threshold};
}

double F1At(const LabelledSet& set, const DetectorParams& p, const std::vector<int>& items,
            const EvalRules& rules, SetMetrics* metrics);

struct SearchOutcome {
  DetectorParams params;
  Scored base, best;  // on all the search's items
};

// `items` in four quarters (as folds are made: shuffled images, contiguous sim frames).
// Quarter 0 is held back from the search; all four judge what the search found.
std::vector<std::vector<int>> Quarters(const LabelledSet& set, const std::vector<int>& items,
                                       unsigned seed) {
  if (set.groups.size() >= 2) {
    // Each building dealt into the four quarters on its own, so every quarter holds some of
    // every building the search sees.
    std::vector<std::vector<int>> quarters(4);
    for (size_t g = 0; g < set.groups.size(); ++g) {
      std::vector<int> mine;
      for (int i : items)
        if (set.items[size_t(i)].group == int(g)) mine.push_back(i);
      if (mine.empty()) continue;
      const auto parts = MakeFolds(set.group_kinds[g], int(mine.size()), 4, seed);
      for (size_t q = 0; q < 4; ++q)
        for (int i : parts[q]) quarters[q].push_back(mine[size_t(i)]);
    }
    for (auto& q : quarters) std::sort(q.begin(), q.end());
    return quarters;
  }
  std::vector<std::vector<int>> quarters;
  for (const auto& q : MakeFolds(set.kind, static_cast<int>(items.size()), 4, seed)) {
    std::vector<int> block;
    for (int i : q) block.push_back(items[static_cast<size_t>(i)]);
    std::sort(block.begin(), block.end());
    quarters.push_back(std::move(block));
  }
  return quarters;
}

SearchOutcome Search(const LabelledSet& set, const DetectorParams& base, const Space& space,
                     const std::vector<int>& items, const TuneOptions& o, int search, int searches,
                     Clock::time_point deadline,
                     const std::function<void(const TuneProgress&)>& progress,
                     const std::atomic<bool>* cancel, std::vector<Evaluation>* history,
                     const std::vector<DetectorParams>& also_consider = {}) {
  const std::vector<std::vector<int>> quarters =
      Quarters(set, items, o.seed + static_cast<unsigned>(search));
  std::vector<int> part;  // what the search sees: quarters 1 to 3
  for (size_t q = 1; q < quarters.size(); ++q)
    part.insert(part.end(), quarters[q].begin(), quarters[q].end());
  std::sort(part.begin(), part.end());
  SearchOutcome out;
  if (o.on_evaluate) o.on_evaluate(base);
  const Scored base_part = Objective(set, base, part, o);
  Scored best = base_part;
  std::vector<std::pair<DetectorParams, Scored>> improvements;  // best-so-far on the part
  int count = 1;
  history->push_back({search, 0, base_part.objective, base_part.threshold});
  auto report = [&] {
    if (progress) progress({search, searches, count, o.evaluations, best.objective});
  };
  report();
  const Eigen::VectorXd origin = space.Normalise(base);
  Cmaes cma(origin, o.sigma, o.seed + 7919u * static_cast<unsigned>(search));
  auto stop = [&] {
    return count >= o.evaluations || (cancel && cancel->load()) ||
           (o.seconds > 0 && Clock::now() > deadline);
  };
  while (!stop()) {
    const std::vector<Eigen::VectorXd> points = cma.Ask();
    std::vector<double> values;
    for (const Eigen::VectorXd& y : points) {
      if (stop()) break;
      const DetectorParams p = space.Apply(base, y);
      // Out of range is evaluated at the nearest bound, and pushed back by a penalty.
      const double outside = (y - y.cwiseMax(0.0).cwiseMin(1.0)).squaredNorm();
      // A configuration the config loader would refuse (crossed limits) is never evaluated,
      // nor ever chosen: it only tells the search to look elsewhere.
      const double reach =
          y.size() ? (y.cwiseMax(0.0).cwiseMin(1.0) - origin).cwiseAbs().maxCoeff() : 0.0;
      if (!Validate(p).empty()) {
        values.push_back(1.0 + outside);
        history->push_back({search, count, 0, p.score.min, true, reach});
        ++count;
        report();
        continue;
      }
      if (o.on_evaluate) o.on_evaluate(p);
      const Scored s = Objective(set, p, part, o);
      values.push_back(-s.objective + outside);
      history->push_back({search, count, s.objective, s.threshold, false, reach});
      ++count;
      if (s.objective > best.objective) {
        best = s;
        improvements.emplace_back(p, s);
      }
      report();
    }
    if (values.size() < points.size()) break;
    cma.Tell(points, values);
  }
  // Each improvement is judged on every quarter at its own threshold: it is kept only if it
  // loses at most max_quarter_loss on any of them, nothing on the held-back quarter, and
  // gains more than min_gain over the four. Small sets are uneven, and a change that trades
  // one kind of picture for another does not carry over to pictures the search never saw.
  // The folds' winners are candidates too (each already held up on a fold it never saw).
  for (const DetectorParams& p : also_consider)
    improvements.emplace_back(p, Scored{0, p.score.min});
  // The cue switches: each flipped on the best found (and on the base), judged by the same rule.
  {
    const bool found_is_base = improvements.empty();
    const DetectorParams found = found_is_base ? base : improvements.back().first;
    const double threshold =
        improvements.empty() ? base.score.min : improvements.back().second.threshold;
    for (const std::string& key : o.switches) {
      const ParamSpec* spec = FindParam(key);
      if (!spec || (spec->type != ParamType::kBool && spec->type != ParamType::kEnum)) continue;
      for (const DetectorParams* from : {&found, &base}) {
        // A boolean flipped; an enum at each of its other values (the other method).
        for (double v = spec->min; v <= spec->max; v += 1) {
          DetectorParams p = *from;
          if (v == spec->get(p) || (spec->type == ParamType::kBool && v != 1 - spec->get(p)))
            continue;
          spec->set(p, v);
          if (Validate(p).empty()) improvements.emplace_back(p, Scored{0, threshold});
        }
        if (found_is_base) break;
      }
    }
  }
  std::vector<double> base_q;
  for (const auto& q : quarters) base_q.push_back(F1At(set, base, q, o.rules, nullptr));
  DetectorParams chosen = base;
  double chosen_gain = 0;
  for (auto& [p, sc] : improvements) {
    DetectorParams candidate = p;
    candidate.score.min = sc.threshold;
    double gain = 0, held_back = 0;
    bool worse = false;
    for (size_t q = 0; q < quarters.size() && !worse; ++q) {
      const double v = F1At(set, candidate, quarters[q], o.rules, nullptr);
      worse = v < base_q[q] - o.max_quarter_loss;
      gain += v - base_q[q];
      if (q == 0) held_back = v;
    }
    if (worse || held_back < base_q[0] || gain <= std::max(chosen_gain, o.min_gain)) continue;
    chosen_gain = gain;
    chosen = candidate;
  }
  out.params = chosen;
  out.base = Objective(set, base, items, o);
  out.best = Objective(set, chosen, items, o);
  return out;
}

double F1At(const LabelledSet& set, const DetectorParams& p, const std::vector<int>& items,
            const EvalRules& rules, SetMetrics* metrics) {
  SetMetrics m = EvaluateSet(set, p, rules, &items);
  const double f1 = SetF1(set, m);
  if (metrics) *metrics = std::move(m);
  return f1;
}

}  // namespace

std::vector<std::string> TunableKeys(const DetectorParams& base, bool with_score) {
  std::vector<std::string> keys;
  for (const ParamSpec& s : ParamTable()) {
    const std::string_view g = s.Group();
    if (g != "geometry" && g != "vertical" && g != "vmerge" && g != "horizontal" && g != "hmerge" &&
        g != "match" && g != "leaf" && (g != "score" || !with_score)) {
      continue;
    }
    if (s.type == ParamType::kEnum || s.type == ParamType::kBool || s.key == "score.min") continue;
    if (!Used(s.key, base)) continue;
    keys.emplace_back(s.key);
  }
  return keys;
}

std::vector<std::string> CueSwitches() {
  return {"leaf.enabled", "leaf.spans_horizon", "leaf.horizon_from_vp", "match.border_jambs",
          "match.method"};
}

std::vector<std::vector<int>> MakeFolds(const LabelledSet& set, int folds, unsigned seed) {
  if (set.groups.size() >= 2) {  // leave one building out: a fold per building
    std::vector<std::vector<int>> out(set.groups.size());
    for (size_t i = 0; i < set.items.size(); ++i)
      out[size_t(std::clamp(set.items[i].group, 0, int(set.groups.size()) - 1))].push_back(int(i));
    std::erase_if(out, [](const std::vector<int>& f) { return f.empty(); });
    return out;
  }
  return MakeFolds(set.kind, static_cast<int>(set.items.size()), folds, seed);
}

std::vector<std::vector<int>> MakeFolds(LabelledSet::Kind kind, int n, int folds, unsigned seed) {
  folds = std::clamp(folds, 1, std::max(1, n));
  std::vector<std::vector<int>> out(static_cast<size_t>(folds));
  if (kind == LabelledSet::Kind::kSim ||
      kind == LabelledSet::Kind::kVideo) {  // neighbours are alike
    for (int i = 0; i < n; ++i) out[static_cast<size_t>(i * folds / n)].push_back(i);
    return out;
  }
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  for (int i = 0; i < n; ++i)
    out[static_cast<size_t>(i % folds)].push_back(order[static_cast<size_t>(i)]);
  for (auto& f : out) std::sort(f.begin(), f.end());
  return out;
}

double TuneResult::MeanBaseTest() const {
  double sum = 0;
  for (const FoldResult& f : folds) sum += f.base_test;
  return folds.empty() ? 0 : sum / static_cast<double>(folds.size());
}

double TuneResult::MeanTunedTest() const {
  double sum = 0;
  for (const FoldResult& f : folds) sum += f.tuned_test;
  return folds.empty() ? 0 : sum / static_cast<double>(folds.size());
}

namespace {

// A trained scorer drops candidates below its own threshold before score.min does: with the
// threshold searched, that floor would hide the curve below it. The same filter, as one
// number: the model's floor moved into score.min (a candidate is kept at score >= both
// either way), so the curve spans every candidate the model scores.
DetectorParams ModelFloorAsScoreMin(const DetectorParams& p) {
  if (!p.score.model || p.score.model->threshold <= 0) return p;
  DetectorParams out = p;
  auto model = std::make_shared<DoorModel>(*p.score.model);
  out.score.min = std::max(p.score.min, model->threshold);
  model->threshold = 0;
  out.score.model = std::move(model);
  return out;
}

// ...and back: the tuned config's model carries the chosen threshold as its own floor, and
// score.min stays as the user had it wherever that filters nothing more.
DetectorParams ScoreMinAsModelFloor(const DetectorParams& p, const DetectorParams& given) {
  if (!p.score.model || p.score.model->threshold > 0) return p;
  DetectorParams out = p;
  auto model = std::make_shared<DoorModel>(*p.score.model);
  model->threshold = p.score.min;
  out.score.model = std::move(model);
  out.score.min = std::min(p.score.min, given.score.min);
  return out;
}

}  // namespace

TuneResult Tune(const LabelledSet& set, const DetectorParams& given, const TuneOptions& o,
                const std::function<void(const TuneProgress&)>& progress,
                const std::atomic<bool>* cancel) {
  const auto start = Clock::now();
  TuneResult r;
  r.model_threshold_searched =
      o.tune_threshold && given.score.model && given.score.model->threshold > 0;
  const DetectorParams base = o.tune_threshold ? ModelFloorAsScoreMin(given) : given;
  r.keys = o.keys.empty() ? TunableKeys(base, o.tune_threshold) : o.keys;
  r.switches = o.switches;
  Space space;
  for (const std::string& k : r.keys) {
    if (const ParamSpec* s = FindParam(k)) space.specs.push_back(s);
  }
  const int k = set.groups.size() >= 2 ? int(set.groups.size()) : o.folds >= 2 ? o.folds : 1;
  const std::vector<std::vector<int>> folds =
      k >= 2 ? MakeFolds(set, k, o.seed) : std::vector<std::vector<int>>{};
  const int searches = static_cast<int>(folds.size()) + 1;
  auto deadline_for = [&](int search) {
    // The time budget is shared out evenly over the searches still to run.
    const double left = o.seconds - std::chrono::duration<double>(Clock::now() - start).count();
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                              std::max(0.0, left) / (searches - search)));
  };
  std::vector<DetectorParams> fold_winners;
  for (int f = 0; f < static_cast<int>(folds.size()); ++f) {
    std::vector<int> train;
    const std::vector<int>& test = folds[static_cast<size_t>(f)];
    for (int g = 0; g < static_cast<int>(folds.size()); ++g) {
      if (g != f)
        train.insert(train.end(), folds[static_cast<size_t>(g)].begin(),
                     folds[static_cast<size_t>(g)].end());
    }
    std::sort(train.begin(), train.end());
    const SearchOutcome s = Search(set, base, space, train, o, f, searches, deadline_for(f),
                                   progress, cancel, &r.history);
    FoldResult fr;
    fr.fold = f;
    fr.train_items = static_cast<int>(train.size());
    fr.test_items = static_cast<int>(test.size());
    fr.base_train = s.base.objective;
    fr.tuned_train = s.best.objective;
    fr.base_test = F1At(set, base, test, o.rules, &fr.base_test_metrics);
    DetectorParams base_thr = base;
    base_thr.score.min = s.base.threshold;
    fr.base_threshold_test = F1At(set, base_thr, test, o.rules, nullptr);
    fr.tuned_test = F1At(set, s.params, test, o.rules, &fr.tuned_test_metrics);
    if (!ChangedKeys(s.params).empty()) fold_winners.push_back(s.params);
    r.folds.push_back(std::move(fr));
    if (cancel && cancel->load()) {
      r.cancelled = true;
      r.tuned = base;
      r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return r;
    }
  }
  std::vector<int> all(set.items.size());
  std::iota(all.begin(), all.end(), 0);
  const SearchOutcome s =
      Search(set, base, space, all, o, searches - 1, searches, deadline_for(searches - 1), progress,
             cancel, &r.history, fold_winners);
  r.tuned = r.model_threshold_searched ? ScoreMinAsModelFloor(s.params, given) : s.params;
  {
    SetMetrics m;
    F1At(set, base, all, o.rules, &m);
    r.doors = m.doors;
  }
  r.base_all = s.base.objective;
  r.tuned_all = s.best.objective;
  r.cancelled = cancel && cancel->load();
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace lintel::tune
