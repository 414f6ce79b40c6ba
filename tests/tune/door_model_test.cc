// The trained candidate scorer: OpenCV's boosted trees converted exactly, the model file read
// strictly, carried by the config, and trained on a labelled set into a working detector.
#include "core/detect/door_model.h"

#include <gtest/gtest.h>

#include <opencv2/ml.hpp>
#include <random>

#include "core/config/config.h"
#include "core/detect/door_features.h"
#include "core/metrics/labelled_set.h"
#include "core/tune/door_model_train.h"

namespace lintel {
namespace {

// Samples whose label is a rule on three features (an interaction the trees must find).
void MakeSamples(int n, unsigned seed, cv::Mat* x, cv::Mat* y) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  x->create(n, kDoorFeatureCount, CV_32F);
  y->create(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < kDoorFeatureCount; ++k) x->at<float>(i, k) = u(rng);
    const float a = x->at<float>(i, kLogAspect), b = x->at<float>(i, kLeafLevel),
                c = x->at<float>(i, kLintelEdge);
    // One label in ten flipped: the trees then differ from round to round.
    y->at<int>(i) = ((a > 0.4f && b < 0.6f) || c > 0.85f) != (u(rng) < 0.1f);
  }
}

// The boost's sum of its trees' outputs (RAW_OUTPUT alone gives the class index).
constexpr int kSum = int(cv::ml::DTrees::PREDICT_SUM) | int(cv::ml::StatModel::RAW_OUTPUT);

TEST(DoorModel, ConvertedTreesGiveOpenCVsRawOutputExactly) {
  cv::Mat x, y;
  MakeSamples(3000, 1, &x, &y);
  auto boost = cv::ml::Boost::create();
  boost->setBoostType(cv::ml::Boost::GENTLE);
  boost->setWeakCount(40);
  boost->setMaxDepth(3);
  boost->setUseSurrogates(false);
  boost->setCVFolds(0);
  ASSERT_TRUE(boost->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y)));
  const DoorModel m = tune::ModelFromBoost(*boost);
  ASSERT_EQ(m.trees.size(), 40u);
  cv::Mat fresh, truth;
  MakeSamples(2000, 2, &fresh, &truth);
  int agree = 0;
  for (int i = 0; i < fresh.rows; ++i) {
    DoorFeatures f;
    for (int k = 0; k < kDoorFeatureCount; ++k) f[size_t(k)] = fresh.at<float>(i, k);
    const float raw = boost->predict(fresh.row(i), cv::noArray(), kSum);
    ASSERT_NEAR(m.Raw(f), raw, 1e-4) << "sample " << i;
    agree += (m.Score(f) >= 0.5f) == (truth.at<int>(i) == 1);
  }
  // The rule is learnt, not only copied: fresh samples are classified right.
  EXPECT_GT(agree, 0.85 * fresh.rows);  // 0.9 at best, with one label in ten flipped
  // Exactly on a split value: OpenCV sends x <= c left, and so does the conversion.
  for (const DoorModel::Node& n : m.trees[0]) {
    if (n.feature < 0) continue;
    cv::Mat row = fresh.row(0).clone();
    row.at<float>(0, n.feature) = std::nextafter(n.split, -1.f);  // the split's c itself
    DoorFeatures f;
    for (int k = 0; k < kDoorFeatureCount; ++k) f[size_t(k)] = row.at<float>(0, k);
    EXPECT_NEAR(m.Raw(f), boost->predict(row, cv::noArray(), kSum), 1e-4);
  }
}

DoorModel SmallModel() {
  DoorModel m;
  m.trees = {{{kHeightShare, 0.5f, 1, 2, 0}, {-1, 0, -1, -1, -0.8f}, {-1, 0, -1, -1, 0.9f}}};
  m.threshold = 0.6;
  return m;
}

TEST(DoorModel, TheFileRoundTripsAndAForeignOrBrokenOneIsRefusedWithTheReason) {
  const DoorModel m = SmallModel();
  std::string error;
  const auto back = DoorModel::FromJson(m.ToJson(), &error);
  ASSERT_TRUE(back) << error;
  DoorFeatures f{};
  f[kHeightShare] = 0.7f;
  EXPECT_FLOAT_EQ(back->Score(f), m.Score(f));
  EXPECT_GT(m.Score(f), 0.8f);
  f[kHeightShare] = 0.2f;
  EXPECT_LT(m.Score(f), 0.2f);
  EXPECT_DOUBLE_EQ(back->threshold, 0.6);

  auto refused = [&](const std::string& from, const std::string& to, const std::string& why) {
    std::string text = m.ToJson();
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::string e;
    EXPECT_FALSE(DoorModel::FromJson(text, &e)) << text;
    EXPECT_NE(e.find(why), std::string::npos) << e;
  };
  refused("\"height_share\"", "\"height\"", "feature 1 is not height_share");
  refused("[1,0.5,1,2,0.0]", "[1,0.5,1,7,0.0]", "out of range");
  refused("[1,0.5,1,2,0.0]", "[1,0.5,0,2,0.0]", "two children after the root");
  refused("\"threshold\":0.6", "\"threshold\":1.5", "\"threshold\" is a score in [0, 1]");
  refused("\"lintel_door_model_version\":1", "\"lintel_door_model_version\":2",
          "not a lintel door model");
}

TEST(DoorModel, TheConfigCarriesItAndAnotherProgramsModelIsAConfigError) {
  Config c;
  c.detector.score.model = std::make_shared<const DoorModel>(SmallModel());
  const std::string text = ConfigToJson(c);
  const ConfigLoad load = ParseConfig(text, "chair.json", Config{});
  ASSERT_TRUE(load.config) << load.errors.at(0);
  ASSERT_TRUE(load.config->detector.score.model);
  EXPECT_EQ(load.config->detector.score.model->ToJson(), c.detector.score.model->ToJson());
  // Without a model nothing is written, and the hand-weighted scorer is what loads.
  EXPECT_EQ(ConfigToJson(Config{}).find("door_model"), std::string::npos);
  std::string broken = text;
  broken.replace(broken.find("\"log_aspect\""), 12, "\"aspect\"");
  const ConfigLoad bad = ParseConfig(broken, "chair.json", Config{});
  ASSERT_FALSE(bad.config);
  EXPECT_NE(bad.errors.at(0).find("chair.json: door_model: feature 0 is not log_aspect"),
            std::string::npos)
      << bad.errors.at(0);
}

TEST(DoorModel, TrainedOnHalfASimCorridorItFindsTheOtherHalfsDoors) {
  std::string error;
  const auto set = LoadSimSet("sim:corridor", {}, -1, 5, {}, &error);
  ASSERT_TRUE(set) << error;
  const ItemSplit split = SplitItems(*set, 0.5);
  ASSERT_FALSE(split.judge.empty());
  tune::TrainOptions o;
  o.trees = 30;
  const DetectorParams base;
  tune::TrainingSamples samples;
  auto model = tune::TrainWithThreshold(*set, base, split.train, o, &samples, &error);
  ASSERT_TRUE(model) << error;
  EXPECT_GT(samples.doors, 10);
  EXPECT_GT(samples.background, 3 * samples.doors);
  EXPECT_GT(model->threshold, 0);
  EXPECT_LE(model->threshold, 1);
  DetectorParams trained = base;
  trained.score.model = std::make_shared<const DoorModel>(*model);
  const SetMetrics after = EvaluateSet(*set, trained, {}, &split.judge);
  // Most doors of frames never trained on, and fewer false doorways than doors found.
  EXPECT_GT(after.Recall(), 0.6) << after.true_positives << " of " << after.doors;
  EXPECT_LT(after.false_positives, after.true_positives);
  // Labels turned upside down give a scorer that finds almost nothing: the labels matter.
  tune::TrainingSamples inverted = samples;
  for (int i = 0; i < inverted.labels.rows; ++i)
    inverted.labels.at<int>(i) = 1 - inverted.labels.at<int>(i);
  auto wrong = tune::TrainDoorModel(inverted, o, &error);
  ASSERT_TRUE(wrong);
  DetectorParams misled = base;
  misled.score.model = std::make_shared<const DoorModel>(*wrong);
  const SetMetrics bad = EvaluateSet(*set, misled, {}, &split.judge);
  EXPECT_LT(bad.F1(), after.F1() - 0.2);
}

TEST(DoorModel, AnIgnoredMeasurementIsUsedByNoTree) {
  // The label's rule uses leaf_level: trained with it ignored, no split is on it, and the
  // trees still learn what they can from the rest; trained with it, they split on it.
  cv::Mat x, y;
  MakeSamples(3000, 3, &x, &y);
  tune::TrainingSamples s;
  s.features = x;
  s.labels = y;
  s.weights = cv::Mat(x.rows, 1, CV_32F, cv::Scalar(1));
  for (int i = 0; i < y.rows; ++i) (y.at<int>(i) ? s.doors : s.background)++;
  tune::TrainOptions o;
  o.trees = 30;
  std::string error;
  auto uses = [](const DoorModel& m, int feature) {
    for (const auto& tree : m.trees)
      for (const DoorModel::Node& n : tree)
        if (n.feature == feature) return true;
    return false;
  };
  const auto with = tune::TrainDoorModel(s, o, &error);
  ASSERT_TRUE(with) << error;
  EXPECT_TRUE(uses(*with, kLeafLevel));
  o.ignored = {kLeafLevel};
  const auto without = tune::TrainDoorModel(s, o, &error);
  ASSERT_TRUE(without) << error;
  EXPECT_FALSE(uses(*without, kLeafLevel));
  EXPECT_TRUE(uses(*without, kLintelEdge));
  // The samples themselves are left as they were.
  EXPECT_NE(cv::countNonZero(s.features.col(kLeafLevel)), 0);
}

TEST(DoorModel, TooFewExamplesAreRefusedWithWhatToDo) {
  tune::TrainingSamples s;
  s.doors = 2;
  s.background = 50;
  std::string error;
  EXPECT_FALSE(tune::TrainDoorModel(s, {}, &error));
  EXPECT_NE(error.find("label more frames"), std::string::npos) << error;
}

TEST(SplitItems, TheFirstPartOfEachBuildingUsesTheRestJudges) {
  LabelledSet set;
  set.groups = {"a", "b"};
  for (int i = 0; i < 10; ++i) {
    LabelledItem item;
    item.group = i < 4 ? 0 : 1;
    set.items.push_back(item);
  }
  ItemSplit s = SplitItems(set, 0.5);
  EXPECT_EQ(s.train, (std::vector<int>{0, 1, 4, 5, 6}));
  EXPECT_EQ(s.judge, (std::vector<int>{2, 3, 7, 8, 9}));
  s = SplitItems(set, 0.5, 1);  // only b is split: all of a is used
  EXPECT_EQ(s.train, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(s.judge, (std::vector<int>{7, 8, 9}));
  EXPECT_EQ(SubSet(set, s.judge).items.size(), 3u);
}

}  // namespace
}  // namespace lintel
