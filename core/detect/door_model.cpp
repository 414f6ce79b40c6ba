// Evaluating, reading and writing a trained candidate scorer.
#include "core/detect/door_model.h"

#include <cmath>

#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel {

using nlohmann::json;

double DoorModel::Raw(const DoorFeatures& f) const {
  double sum = 0;
  for (const std::vector<Node>& tree : trees) {
    int n = 0;
    for (int guard = 0; guard < 64 && tree[size_t(n)].feature >= 0; ++guard) {
      const Node& node = tree[size_t(n)];
      n = f[size_t(node.feature)] < node.split ? node.left : node.right;
    }
    sum += tree[size_t(n)].value;
  }
  return sum;
}

float DoorModel::Score(const DoorFeatures& f) const {
  return float(1.0 / (1.0 + std::exp(-scale * Raw(f))));
}

nlohmann::json DoorModel::ToJsonValue() const {
  json names = json::array();
  for (int k = 0; k < kDoorFeatureCount; ++k) names.push_back(DoorFeatureName(k));
  json t = json::array();
  for (const std::vector<Node>& tree : trees) {
    json nodes = json::array();
    for (const Node& n : tree) nodes.push_back({n.feature, n.split, n.left, n.right, n.value});
    t.push_back(nodes);
  }
  return {{"lintel_door_model_version", 1}, {"features", names}, {"scale", scale},
          {"threshold", threshold},         {"trees", t},        {"trained", trained}};
}

std::string DoorModel::ToJson() const { return JsonText(ToJsonValue()) + "\n"; }

std::shared_ptr<const DoorModel> MeasureOnlyModel() {
  static const auto model = [] {
    auto m = std::make_shared<DoorModel>();
    m->threshold = 0;
    return std::shared_ptr<const DoorModel>(m);
  }();
  return model;
}

std::optional<DoorModel> DoorModel::FromJson(const std::string& text, std::string* error) {
  std::string why;
  const auto j = ParseJsonStrict(text, &why);
  if (!j) {
    *error = why;
    return std::nullopt;
  }
  return FromJsonValue(*j, error);
}

std::optional<DoorModel> DoorModel::FromJsonValue(const nlohmann::json& root, std::string* error) {
  static const json kNull;
  auto at = [&](const char* key) -> const json& {
    const auto it = root.find(key);
    return it == root.end() ? kNull : *it;
  };
  auto fail = [&](const std::string& w) {
    *error = w;
    return std::nullopt;
  };
  if (!root.is_object() || !at("lintel_door_model_version").is_number_integer() ||
      at("lintel_door_model_version").get<long long>() != 1)
    return fail("not a lintel door model (lintel_door_model_version 1)");
  const json& names = at("features");
  if (!names.is_array() || names.size() != size_t(kDoorFeatureCount))
    return fail("its features are not this program's (" + std::to_string(kDoorFeatureCount) +
                " measurements): train it again");
  for (int k = 0; k < kDoorFeatureCount; ++k)
    if (!names[size_t(k)].is_string() || names[size_t(k)].get<std::string>() != DoorFeatureName(k))
      return fail("feature " + std::to_string(k) + " is not " + DoorFeatureName(k) +
                  ": train it again");
  DoorModel m;
  if (!at("scale").is_number() || !at("threshold").is_number())
    return fail("\"scale\" and \"threshold\" must be numbers");
  m.scale = at("scale").get<double>();
  m.threshold = at("threshold").get<double>();
  if (!std::isfinite(m.scale) || !(m.threshold >= 0 && m.threshold <= 1))
    return fail("\"threshold\" is a score in [0, 1]");
  const json& trees = at("trees");
  if (!trees.is_array() || trees.empty()) return fail("\"trees\" must list the trees");
  for (size_t t = 0; t < trees.size(); ++t) {
    const json& nodes = trees[t];
    if (!nodes.is_array() || nodes.empty() || nodes.size() > 4096)
      return fail("tree " + std::to_string(t) + ": expected 1 to 4096 nodes");
    std::vector<Node> tree;
    for (const json& n : nodes) {
      if (!n.is_array() || n.size() != 5 || !n[1].is_number() || !n[4].is_number())
        return fail("tree " + std::to_string(t) +
                    ": a node is [feature, split, left, right, value]");
      const auto feature = JsonInt(n[0], -1, kDoorFeatureCount - 1);
      const auto left = JsonInt(n[2], -1, long(nodes.size()) - 1);
      const auto right = JsonInt(n[3], -1, long(nodes.size()) - 1);
      if (!feature || !left || !right)
        return fail("tree " + std::to_string(t) + ": a node's feature or child is out of range");
      Node node{int(*feature), n[1].get<float>(), int(*left), int(*right), n[4].get<float>()};
      if (node.feature >= 0 && (node.left <= 0 || node.right <= 0))
        return fail("tree " + std::to_string(t) + ": a split needs two children after the root");
      tree.push_back(node);
    }
    m.trees.push_back(std::move(tree));
  }
  m.trained = at("trained");
  return m;
}

std::optional<std::shared_ptr<const DoorModel>> LoadDoorModel(const std::string& path,
                                                              std::string* error) {
  std::string text;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, error, "door model")) return std::nullopt;
  std::string why;
  auto m = DoorModel::FromJson(text, &why);
  if (!m) {
    *error = path + ": " + why;
    return std::nullopt;
  }
  return std::make_shared<const DoorModel>(std::move(*m));
}

}  // namespace lintel
