// A trained candidate scorer: boosted decision trees over the measurements of door_features.h,
// read from a versioned JSON file (trained by `lintel --no-gui train`, core/tune/
// door_model_train.h), evaluated here without any machine-learning library: a few hundred
// comparisons per candidate.
//
//   {"lintel_door_model_version": 1, "features": ["log_aspect", ...], "scale": 2,
//    "threshold": 0.55, "trees": [[[feature, split, left, right, value], ...], ...],
//    "trained": {"command": "...", "sets": [...], "date": "..."}}
//
// A node with feature -1 is a leaf (its value is added); otherwise x[feature] < split goes
// left. The score is the logistic of scale x the sum of the leaves reached.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/detect/door_features.h"

namespace lintel {

struct DoorModel {
  struct Node {
    int feature = -1;  // -1: a leaf
    float split = 0;
    int left = -1, right = -1;  // node indices within the tree
    float value = 0;            // a leaf's
  };
  std::vector<std::vector<Node>> trees;  // each tree's root is its node 0
  double scale = 2;                      // logistic(scale * sum): Gentle AdaBoost's log-odds / 2
  double threshold = 0.5;                // candidates below this score are dropped
  nlohmann::json trained;                // how it was made (command, sets, date), for people

  double Raw(const DoorFeatures& f) const;
  float Score(const DoorFeatures& f) const;  // in (0, 1)
  nlohmann::json ToJsonValue() const;
  std::string ToJson() const;
  // nullopt with *error (the file's problem) for a bad or foreign model file: unknown
  // version, features other than this program's, a node out of range.
  static std::optional<DoorModel> FromJson(const std::string& text, std::string* error);
  static std::optional<DoorModel> FromJsonValue(const nlohmann::json& j, std::string* error);
};

// A model with no trees and threshold 0: every candidate scores 0.5. The pipeline run with it
// computes exactly what a trained model would see (the training's candidates come from it).
std::shared_ptr<const DoorModel> MeasureOnlyModel();

std::optional<std::shared_ptr<const DoorModel>> LoadDoorModel(const std::string& path,
                                                              std::string* error);

}  // namespace lintel
