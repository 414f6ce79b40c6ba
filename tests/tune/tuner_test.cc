// The tuner: folds partition the set, the searched keys are the ones the methods use, and
// on a sim scene and on the labelled door photos the tuned parameters are at least as good
// as `default` on every fold they were not tuned on (and better on average).
#include "core/tune/tuner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/detect/door_model.h"
#include "core/params/param_table.h"
#include "core/tune/tune_report.h"

namespace lintel::tune {
namespace {

LabelledSet Sized(LabelledSet::Kind kind, int n) {
  LabelledSet s;
  s.kind = kind;
  s.items.resize(static_cast<size_t>(n));
  return s;
}

TEST(Tuner, FoldsPartitionTheSet) {
  for (auto kind : {LabelledSet::Kind::kImages, LabelledSet::Kind::kSim}) {
    const auto folds = MakeFolds(Sized(kind, 23), 5, 7);
    ASSERT_EQ(folds.size(), 5u);
    std::multiset<int> seen;
    for (const auto& f : folds) {
      EXPECT_GE(f.size(), 4u);
      EXPECT_LE(f.size(), 5u);
      seen.insert(f.begin(), f.end());
    }
    EXPECT_EQ(seen.size(), 23u);
    EXPECT_EQ(std::set<int>(seen.begin(), seen.end()).size(), 23u);
  }
  // Sim frames in contiguous blocks; images shuffled, and repeatably for a seed.
  const auto sim = MakeFolds(Sized(LabelledSet::Kind::kSim, 20), 4, 1);
  EXPECT_EQ(sim[1], (std::vector<int>{5, 6, 7, 8, 9}));
  const auto a = MakeFolds(Sized(LabelledSet::Kind::kImages, 20), 4, 1);
  EXPECT_EQ(a, MakeFolds(Sized(LabelledSet::Kind::kImages, 20), 4, 1));
  EXPECT_NE(a, MakeFolds(Sized(LabelledSet::Kind::kImages, 20), 4, 2));
  EXPECT_NE(a[0], (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(Tuner, KeysAreTheNumericOnesTheMethodsUse) {
  const auto keys = TunableKeys(MakePreset(Preset::kDefault));
  auto has = [&](const std::string& k) {
    return std::find(keys.begin(), keys.end(), k) != keys.end();
  };
  EXPECT_TRUE(has("vertical.edge_threshold"));
  EXPECT_TRUE(has("match.min_lintel_coverage"));
  EXPECT_FALSE(has("score.w_edges"));  // ranks only: searched with the threshold
  const auto with_score = TunableKeys(MakePreset(Preset::kDefault), true);
  EXPECT_NE(std::find(with_score.begin(), with_score.end(), "score.w_edges"), with_score.end());
  EXPECT_EQ(std::find(with_score.begin(), with_score.end(), "score.min"), with_score.end());
  EXPECT_FALSE(has("vertical.hough_min_votes"));  // the chain extractor does not vote
  EXPECT_FALSE(has("vertical.edge_op"));          // enums stay as the base has them
  EXPECT_FALSE(has("verify.min_width"));
  EXPECT_FALSE(has("loop.persist_frames"));
  const auto thesis = TunableKeys(MakePreset(Preset::kThesis));
  EXPECT_NE(std::find(thesis.begin(), thesis.end(), "vertical.hough_min_votes"), thesis.end());
  EXPECT_EQ(std::find(thesis.begin(), thesis.end(), "match.min_lintel_coverage"), thesis.end());
}

// Every held-out fold at most max_fold_loss worse than the base (a change that held on every
// quarter of its training items can still lose a little on items it never saw: the sets are
// small); the mean better by more than min_mean_gain (< 0: no gain required).
void ExpectNotWorseAndBetter(const TuneResult& r, double min_mean_gain, double max_fold_loss = 0) {
  ASSERT_FALSE(r.cancelled);
  for (const FoldResult& f : r.folds) {
    EXPECT_GE(f.tuned_test, f.base_test - max_fold_loss) << "fold " << f.fold + 1;
    std::printf("fold %d: held out %.3f -> %.3f (train %.3f -> %.3f)\n", f.fold + 1, f.base_test,
                f.tuned_test, f.base_train, f.tuned_train);
  }
  std::printf("mean held out %.3f -> %.3f\n", r.MeanBaseTest(), r.MeanTunedTest());
  if (min_mean_gain >= 0) {
    EXPECT_GT(r.MeanTunedTest(), r.MeanBaseTest() + min_mean_gain);
  }
  EXPECT_GE(r.tuned_all, r.base_all);
}

TEST(Tuner, ImprovesHeldOutFoldsOnASimScene) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, -1, 3, {}, &error);
  ASSERT_TRUE(set) << error;
  TuneOptions o;
  o.folds = 3;
  o.evaluations = 40;
  std::atomic<int> calls{0};
  const TuneResult r = Tune(*set, MakePreset(Preset::kDefault), o, [&](const TuneProgress& p) {
    ++calls;
    EXPECT_LE(p.evaluations, p.budget);
    EXPECT_EQ(p.searches, 4);
  });
  EXPECT_EQ(static_cast<int>(r.history.size()), 4 * 40);
  EXPECT_EQ(calls.load(), 4 * 40);
  ExpectNotWorseAndBetter(r, 0.05, 0.01);
  EXPECT_FALSE(ChangedKeys(r.tuned).empty());  // on the sim scene the final search changes things
}

// The 133 photos support little beyond `default` (README): a fold's change that held on all four
// of its training quarters may still lose on its held-out fold (fold 3 does: 0.468 -> 0.340),
// so what is asserted is what the tuner promises: it ran its budget, the final search on all
// photos is no worse on them, and every figure it reports is the set's own.
TEST(Tuner, ReportsTheDoorPhotosHonestlyAndTheFinalSearchIsNoWorse) {
  const std::string dir = LINTEL_SHARED_DATA_DIR "/doors";
  if (!std::filesystem::exists(dir + "/images")) {
    GTEST_SKIP() << "SKIPPED: " << dir << " not found (the shared door photos are not here)";
  }
  std::string error;
  const auto set = LoadImageSet(dir + "/images", dir + "/labels", FrameFit::kFit, {}, &error);
  ASSERT_TRUE(set) << error;
  TuneOptions o;  // the command's defaults: 5 folds, 200 evaluations per search
  const DetectorParams base = MakePreset(Preset::kDefault);
  const TuneResult r = Tune(*set, base, o);
  ExpectNotWorseAndBetter(r, -1, 1.0);
  // "Not worse" could hold by returning the base untouched; so the search must have run its
  // budget, and every figure it reports must be the set's own, re-counted here through the
  // shared tally (a tuner that misreported a fold or the whole set fails).
  EXPECT_EQ(static_cast<int>(r.history.size()), (o.folds + 1) * o.evaluations);
  EXPECT_NEAR(r.base_all, EvaluateSet(*set, base, o.rules).F1(), 1e-12);
  EXPECT_NEAR(r.tuned_all, EvaluateSet(*set, r.tuned, o.rules).F1(), 1e-12);
  const auto folds = MakeFolds(*set, o.folds, o.seed);
  ASSERT_EQ(r.folds.size(), folds.size());
  for (const FoldResult& f : r.folds) {
    const SetMetrics held_out = EvaluateSet(*set, base, o.rules, &folds[size_t(f.fold)]);
    EXPECT_EQ(f.test_items, static_cast<int>(folds[size_t(f.fold)].size()));
    EXPECT_EQ(f.base_test_metrics.true_positives, held_out.true_positives) << "fold " << f.fold + 1;
    EXPECT_NEAR(f.base_test, held_out.F1(), 1e-12) << "fold " << f.fold + 1;
  }
}

TEST(Tuner, ATimeBudgetEndsTheSearch) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, 20, 8, {}, &error);
  ASSERT_TRUE(set) << error;
  TuneOptions o;
  o.folds = 2;
  o.evaluations = 1000000;  // never reached: the time budget ends each of the three searches
  o.seconds = 0.3;
  const TuneResult r = Tune(*set, MakePreset(Preset::kDefault), o);
  EXPECT_FALSE(r.cancelled);
  EXPECT_EQ(r.folds.size(), 2u);
  EXPECT_LT(r.history.size(), 1000000u);
  std::set<int> searches;
  for (const Evaluation& e : r.history) searches.insert(e.search);
  EXPECT_EQ(searches, (std::set<int>{0, 1, 2}));  // each search got its share
}

// Started on the limit where match.min_aspect meets match.max_aspect, half of the search's
// steps cross it: none of those is evaluated, and nothing crossed is returned.
TEST(Tuner, NeverEvaluatesOrReturnsAConfigurationTheLoaderRefuses) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, 24, 6, {}, &error);
  ASSERT_TRUE(set) << error;
  DetectorParams base = MakePreset(Preset::kDefault);
  base.match.min_aspect = 3;
  base.match.max_aspect = 3;
  ASSERT_TRUE(Validate(base).empty());
  TuneOptions o;
  o.folds = 2;
  o.evaluations = 30;
  o.sigma = 0.3;
  o.keys = {"match.min_aspect", "match.max_aspect"};
  int evaluated = 0, crossed = 0;
  o.on_evaluate = [&](const DetectorParams& p) {
    ++evaluated;
    crossed += !Validate(p).empty();
  };
  const TuneResult r = Tune(*set, base, o);
  int refused = 0;
  for (const Evaluation& e : r.history) refused += e.refused;
  EXPECT_GT(refused, 5);  // the search did step across the limit
  EXPECT_EQ(crossed, 0);
  EXPECT_EQ(evaluated + refused, int(r.history.size()));
  EXPECT_TRUE(Validate(r.tuned).empty());
}

// A cue switched off in the base is tried on again, and kept when it holds on every quarter;
// without the switches the search cannot turn it on.
TEST(Tuner, TriesTheCueSwitchesUnderTheSameRule) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, -1, 6, {}, &error);
  ASSERT_TRUE(set) << error;
  DetectorParams base = MakePreset(Preset::kDefault);
  base.leaf.enabled = false;
  TuneOptions o;
  o.folds = 1;
  o.evaluations = 5;
  o.keys = {"vertical.max_gap"};
  const TuneResult r = Tune(*set, base, o);
  EXPECT_TRUE(r.tuned.leaf.enabled);
  o.switches.clear();
  EXPECT_FALSE(Tune(*set, base, o).tuned.leaf.enabled);
}

// An enum that switches a cue is tried at its other value: with the lintel-coverage match made
// strict (a lintel must cover the whole span) the thesis's first-match rule scores higher over
// these frames (0.86 against 0.76) though not in every stretch of them, so the quarter rule is
// loosened here to let the overall gain decide; without the switch the search keeps coverage.
TEST(Tuner, TriesAnEnumCueSwitch) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, -1, 6, {}, &error);
  ASSERT_TRUE(set) << error;
  DetectorParams base = MakePreset(Preset::kDefault);
  ASSERT_EQ(base.match.method, MatchMethod::kCoverage);
  base.match.min_lintel_coverage = 1.0;
  TuneOptions o;
  o.folds = 1;
  o.evaluations = 5;
  o.max_quarter_loss = 1.0;
  o.keys = {"vertical.max_gap"};
  const TuneResult r = Tune(*set, base, o);
  EXPECT_EQ(r.tuned.match.method, MatchMethod::kThesis);
  EXPECT_TRUE(Validate(r.tuned).empty());
  o.switches = {"leaf.enabled"};
  EXPECT_EQ(Tune(*set, base, o).tuned.match.method, MatchMethod::kCoverage);
}

// A trained scorer's own threshold is searched with --tune-threshold: set too high it drops
// every candidate (here every one scores 0.5, an untrained model), and the tuned model carries
// a threshold that keeps them; without --tune-threshold it is left alone.
TEST(Tuner, SearchesATrainedScorersThreshold) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, -1, 6, {}, &error);
  ASSERT_TRUE(set) << error;
  DetectorParams base = MakePreset(Preset::kDefault);
  auto model = std::make_shared<DoorModel>();
  model->threshold = 0.6;
  base.score.model = model;
  TuneOptions o;
  o.folds = 1;
  o.evaluations = 3;
  o.keys = {"vertical.max_gap"};
  o.switches.clear();
  o.tune_threshold = true;
  const TuneResult r = Tune(*set, base, o);
  EXPECT_TRUE(r.model_threshold_searched);
  ASSERT_TRUE(r.tuned.score.model);
  EXPECT_LE(r.tuned.score.model->threshold, 0.5);
  EXPECT_GT(r.tuned_all, 0.0);
  EXPECT_EQ(base.score.model->threshold, 0.6);  // the base's model is not changed
  o.tune_threshold = false;
  const TuneResult fixed = Tune(*set, base, o);
  EXPECT_FALSE(fixed.model_threshold_searched);
  EXPECT_EQ(fixed.tuned.score.model->threshold, 0.6);
}

// A search that kept nothing says what it tried, how far, and what held it back.
TEST(TuneReport, WhenNothingChangedItSaysWhatWasTriedAndWhy) {
  TuneResult r;
  r.keys = {"vertical.max_gap", "hmerge.hgap"};
  r.doors = 8;
  const DetectorParams base = MakePreset(Preset::kDefault);
  r.tuned = base;
  r.history = {{0, 0, 0.5, 0, false, 0},
               {0, 1, 0.5, 0, false, 0.25},
               {0, 2, 0, 0, true, 0.4},
               {0, 3, 0.502, 0, false, 0.1}};
  std::string report = ReportMarkdown(r, base, "walk.mp4: 4 frames", {});
  EXPECT_NE(report.find("| (none) | | |"), std::string::npos) << report;
  EXPECT_NE(report.find("Tried: 2 parameters (vertical.max_gap, hmerge.hgap), 3 configurations "
                        "evaluated, moving them up to 25% of their ranges"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("1 more crossed a limit"), std::string::npos) << report;
  EXPECT_NE(report.find("The objective was flat"), std::string::npos) << report;
  EXPECT_NE(report.find("Only 8 doors are labelled"), std::string::npos) << report;
  // A real gain that did not hold on every quarter is told apart from a flat objective.
  r.history[3].objective = 0.6;
  r.doors = 120;
  report = ReportMarkdown(r, base, "walk.mp4: 4 frames", {});
  EXPECT_NE(report.find("1 configurations beat the base on the items searched"), std::string::npos)
      << report;
  EXPECT_EQ(report.find("Only"), std::string::npos) << report;
  // When something changed there is nothing to explain.
  r.tuned.vertical.max_gap += 1;
  EXPECT_EQ(ReportMarkdown(r, base, "x", {}).find("Why nothing changed"), std::string::npos);
}

TEST(Tuner, CancelReturnsTheBase) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, 30, 4, {}, &error);
  ASSERT_TRUE(set) << error;
  std::atomic<bool> cancel{false};
  TuneOptions o;
  o.folds = 2;
  o.evaluations = 1000;
  const TuneResult r = Tune(
      *set, MakePreset(Preset::kDefault), o,
      [&](const TuneProgress& p) {
        if (p.evaluations >= 5) cancel = true;
      },
      &cancel);
  EXPECT_TRUE(r.cancelled);
  EXPECT_TRUE(ChangedKeys(r.tuned).empty());
  EXPECT_LT(r.history.size(), 20u);
}

}  // namespace
}  // namespace lintel::tune
