// Training the candidate scorer of door_model.h: every jamb-pair candidate the pipeline makes
// on a labelled set, labelled by the set's own matching rules, and Gentle AdaBoost over their
// measurements (OpenCV's ml module), converted to the model file's trees.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/detect/door_model.h"
#include "core/metrics/set_metrics.h"

namespace cv::ml {
class Boost;
}

namespace lintel::tune {

struct TrainOptions {
  int trees = 100;  // boosting rounds
  int depth = 3;    // of each tree
  // A candidate is a door example when it matches a door that must be found at this IoU, and a
  // background example when it matches nothing at the set's own IoU (EvalRules::min_iou); in
  // between (a loose box on a door, a door that need not be found) it is not used.
  double positive_iou = 0.5;
  EvalRules rules;
  int max_negatives_per_item = 60;  // a random sample, weighted back up to the item's count
  // Every building of the set weighs alike; the items of `heavy_group` (the user's own
  // building among others; -1 none) heavy_weight times more.
  int heavy_group = -1;
  double heavy_weight = 4;
  unsigned seed = 1;
  // Measurements the trees may not use (DoorFeature values): those that depend on the camera
  // rather than the door (where in the image it sits, how bright the building is), for a
  // scorer meant for buildings and cameras it was not trained on.
  std::vector<int> ignored;
};

struct TrainingSamples {
  cv::Mat features;  // CV_32F, one row per candidate, kDoorFeatureCount columns
  cv::Mat labels;    // CV_32S, 1 door, 0 background
  cv::Mat weights;   // CV_32F
  int doors = 0, background = 0, skipped = 0;
};

// Candidates of `items` of the set under `params` (its methods and geometry; any model in it
// is ignored), in parallel.
TrainingSamples CollectSamples(const LabelledSet& set, const DetectorParams& params,
                               const std::vector<int>& items, const TrainOptions& options,
                               const WorkControl& control = {});

// The boosted trees, threshold 0.5 (TrainDoorModel's caller chooses it on the training
// items); nullopt with *error when there are too few examples of either kind.
std::optional<DoorModel> TrainDoorModel(const TrainingSamples& samples, const TrainOptions& options,
                                        std::string* error);

// A trained two-class Gentle AdaBoost as the model file's trees: Raw() equals the boost's raw
// output (the sum of its trees) for every sample.
DoorModel ModelFromBoost(const cv::ml::Boost& boost);

// The model trained on `items` (their samples left in *samples) with the threshold of the best
// F1 (of several buildings, the best mean of their F1s) on scores it did not fit: each half of
// every building scored by a model trained on the other half. nullopt with *error as
// TrainDoorModel, or when cancelled.
std::optional<DoorModel> TrainWithThreshold(const LabelledSet& set, const DetectorParams& params,
                                            const std::vector<int>& items,
                                            const TrainOptions& options, TrainingSamples* samples,
                                            std::string* error, const WorkControl& control = {});

}  // namespace lintel::tune
