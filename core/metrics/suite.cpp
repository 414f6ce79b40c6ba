// Loading and scoring a suite of buildings.
#include "core/metrics/suite.h"

#include <cstdlib>
#include <filesystem>

#include "core/eval/stills_labels.h"
#include "core/util/json_read.h"

namespace lintel {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ${NAME} from the environment, else from `defaults` (paths there relative to `base`).
std::optional<std::string> Expand(const std::string& text,
                                  const std::map<std::string, std::string>& defaults,
                                  const fs::path& base, std::string* error) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "${") != 0) {
      out += text[i++];
      continue;
    }
    const size_t close = text.find('}', i);
    if (close == std::string::npos) {
      *error = "\"" + text + "\": an unclosed ${";
      return std::nullopt;
    }
    const std::string name = text.substr(i + 2, close - i - 2);
    if (const char* v = std::getenv(name.c_str()); v && *v) {
      out += v;
    } else if (auto d = defaults.find(name); d != defaults.end()) {
      auto inner = Expand(d->second, defaults, base, error);
      if (!inner) return std::nullopt;
      out += fs::path(*inner).is_absolute() ? *inner : (base / *inner).lexically_normal().string();
    } else {
      *error = "\"" + text + "\": ${" + name + "} is not set and the suite gives no default";
      return std::nullopt;
    }
    i = close + 1;
  }
  if (!out.empty() && !fs::path(out).is_absolute()) out = (base / out).lexically_normal().string();
  return out;
}

}  // namespace

std::vector<std::string> Suite::Buildings() const {
  std::vector<std::string> out;
  for (const SuiteSet& s : sets)
    if (std::find(out.begin(), out.end(), s.building) == out.end()) out.push_back(s.building);
  return out;
}

std::optional<Suite> LoadSuite(const std::string& path, std::string* error) {
  std::string text;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, error, "suite file")) return std::nullopt;
  std::string why;
  const auto root = ParseJsonStrict(text, &why);
  auto fail = [&](const std::string& w) {
    *error = path + ": " + w;
    return std::nullopt;
  };
  if (!root) return fail(why);
  if (!root->is_object() || root->value("lintel_suite_version", 0) != 1)
    return fail("expected {\"lintel_suite_version\": 1, \"sets\": [...]}");
  for (const auto& item : root->items())
    if (item.key() != "lintel_suite_version" && item.key() != "defaults" && item.key() != "sets")
      return fail("unknown key \"" + item.key() + "\"");
  std::map<std::string, std::string> defaults;
  if (root->contains("defaults")) {
    if (!(*root)["defaults"].is_object()) return fail("\"defaults\" must map names to paths");
    for (const auto& d : (*root)["defaults"].items()) {
      if (!d.value().is_string()) return fail("defaults." + d.key() + " must be a path");
      defaults[d.key()] = d.value().get<std::string>();
    }
  }
  if (!root->contains("sets") || !(*root)["sets"].is_array() || (*root)["sets"].empty())
    return fail("\"sets\" must list at least one set");
  std::error_code ec;
  const fs::path base = fs::absolute(fs::path(path), ec).parent_path();
  Suite suite;
  suite.path = path;
  const json& sets = (*root)["sets"];
  for (size_t i = 0; i < sets.size(); ++i) {
    const json& j = sets[i];
    const std::string at = "sets[" + std::to_string(i) + "]: ";
    if (!j.is_object()) return fail(at + "each set is an object");
    for (const auto& item : j.items())
      if (item.key() != "building" && item.key() != "video" && item.key() != "images" &&
          item.key() != "stills" && item.key() != "yolo" && item.key() != "labels" &&
          item.key() != "frames" && item.key() != "every")
        return fail(at + "unknown key \"" + item.key() + "\"");
    SuiteSet s;
    if (!j.contains("building") || !j["building"].is_string() ||
        j["building"].get<std::string>().empty())
      return fail(at + "\"building\" names the building");
    s.building = j["building"].get<std::string>();
    auto path_of = [&](const char* key) -> std::optional<std::string> {
      if (!j[key].is_string()) {
        why = std::string("\"") + key + "\" must be a path";
        return std::nullopt;
      }
      return Expand(j[key].get<std::string>(), defaults, base, &why);
    };
    std::optional<std::string> source, labels;
    if (j.contains("video")) {
      s.kind = SuiteSet::Kind::kVideo;
      source = path_of("video");
      if (source && j.contains("labels")) labels = path_of("labels");
      if (j.contains("frames")) {
        const json& f = j["frames"];
        // -1: not a frame number (JsonInt refuses negatives here).
        long long first = -1, last = -1;
        if (f.is_array() && f.size() == 2) {
          first = JsonInt(f[0], 0, 100000000).value_or(-1);
          last = JsonInt(f[1], 0, 100000000).value_or(-1);
        }
        if (first < 0 || last < first) return fail(at + "\"frames\" is [first, last]");
        s.first = int(first);
        s.last = int(last);
      }
    } else if (j.contains("stills")) {
      s.kind = SuiteSet::Kind::kStills;
      labels = path_of("stills");
      if (labels && j.contains("images")) source = path_of("images");
    } else if (j.contains("yolo")) {
      s.kind = SuiteSet::Kind::kImages;
      labels = path_of("yolo");
      if (labels && j.contains("images")) source = path_of("images");
    } else {
      return fail(at +
                  "a set is a \"video\" with \"labels\", \"stills\" with \"images\", or "
                  "\"images\" with \"yolo\" labels");
    }
    if (j.contains("every")) {
      const auto every = JsonInt(j["every"], 1, 1000);
      if (!every) return fail(at + "\"every\" is a whole number from 1 (every N-th image)");
      s.every = int(*every);
    }
    if (!source || !labels)
      return fail(at + (why.empty()
                            ? std::string("its labels and images (or video) are both needed")
                            : why));
    s.source = *source;
    s.labels = *labels;
    suite.sets.push_back(std::move(s));
  }
  return suite;
}

void YoloToDoorLabels(LabelledItem* item) {
  VideoFrameLabels f;
  f.frame = item->source_index;
  // The source image's size, from the camera frame and its scale.
  const float w = float(item->frame_size.width * item->scale.x);
  const float h = float(item->frame_size.height * item->scale.y);
  const float margin = 2;  // px: a box this close to the border is cut by it
  for (const LabelBox& l : item->labels) {
    if (l.cls == 0) {
      VideoDoorLabel d;
      d.box = l.box;
      d.full = l.box.x > margin && l.box.y > margin && l.box.x + l.box.width < w - margin &&
               l.box.y + l.box.height < h - margin;
      d.near = l.box.height >= kNearMinHeightShare * h;
      f.doors.push_back(d);
    } else if (l.cls == 2 || l.cls == 3) {
      f.distractors.push_back({l.box, l.cls == 2 ? "cabinet" : "fridge"});
    }
  }
  item->video = std::move(f);
}

std::vector<std::string> SuiteData::Buildings() const {
  std::vector<std::string> out;
  for (const Set& s : sets)
    if (std::find(out.begin(), out.end(), s.building) == out.end()) out.push_back(s.building);
  return out;
}

std::vector<std::pair<size_t, size_t>> SuiteData::Items(const std::string& building,
                                                        bool except) const {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t s = 0; s < sets.size(); ++s)
    if ((sets[s].building == building) != except)
      for (size_t i = 0; i < sets[s].set.items.size(); ++i) out.push_back({s, i});
  return out;
}

SuiteData LoadSuiteData(const Suite& suite, FrameFit fit, const WorkControl& control) {
  SuiteData data;
  for (const SuiteSet& s : suite.sets) {
    std::string error;
    std::error_code ec;
    const std::string name = s.building + " (" + s.labels + ")";
    if (!fs::exists(s.labels, ec) || !fs::exists(s.source, ec)) {
      data.skipped.push_back(s.building + ": SKIPPED, " +
                             (!fs::exists(s.source, ec) ? s.source : s.labels) +
                             " is not here (see resources/buildings/README.md)");
      continue;
    }
    std::optional<LabelledSet> set;
    if (s.kind == SuiteSet::Kind::kVideo)
      set = LoadVideoSet(s.source, s.labels, fit, s.first, s.last, control, &error);
    else if (s.kind == SuiteSet::Kind::kStills)
      set = LoadStillsSet(s.labels, s.source, fit, control, &error);
    else
      set = LoadImageSet(s.source, s.labels, fit, control, &error);
    if (!set) {
      data.skipped.push_back(s.building + ": SKIPPED, " + error);
      continue;
    }
    if (s.kind == SuiteSet::Kind::kImages)
      for (LabelledItem& item : set->items) YoloToDoorLabels(&item);
    if (s.every > 1) {
      std::vector<LabelledItem> kept;
      for (size_t i = 0; i < set->items.size(); i += size_t(s.every))
        kept.push_back(std::move(set->items[i]));
      set->items = std::move(kept);
    }
    for (const std::string& p : set->problems) data.problems.push_back(s.building + ": " + p);
    data.sets.push_back({s.building, std::move(*set)});
  }
  return data;
}

LabelledSet MergeSuite(const SuiteData& data) {
  LabelledSet out;
  out.kind = LabelledSet::Kind::kStills;
  out.groups = data.Buildings();
  out.group_kinds.assign(out.groups.size(), LabelledSet::Kind::kStills);
  for (const SuiteData::Set& s : data.sets) {
    const int group =
        int(std::find(out.groups.begin(), out.groups.end(), s.building) - out.groups.begin());
    out.group_kinds[size_t(group)] = s.set.kind;
    for (LabelledItem item : s.set.items) {
      item.group = group;
      item.name = s.building + ": " + item.name;
      out.items.push_back(std::move(item));
    }
    if (out.source.empty()) out.source = s.set.source;
  }
  out.problems = data.problems;
  return out;
}

SuiteMetrics EvaluateSuite(const SuiteData& data, const DetectorParams& params,
                           const EvalRules& rules, const std::vector<std::string>& only) {
  SuiteMetrics out;
  std::vector<ItemOutcome> all;
  std::vector<int> all_index;
  for (const std::string& b : data.Buildings()) {
    if (!only.empty() && std::find(only.begin(), only.end(), b) == only.end()) continue;
    std::vector<ItemOutcome> outcomes;
    std::vector<int> index;
    for (const SuiteData::Set& s : data.sets) {
      if (s.building != b) continue;
      SetMetrics m = EvaluateSet(s.set, params, rules);
      for (size_t i = 0; i < m.outcomes.size(); ++i) {
        index.push_back(int(outcomes.size()));
        outcomes.push_back(m.outcomes[i]);
        all_index.push_back(int(all.size()));
        all.push_back(m.outcomes[i]);
      }
    }
    out.buildings.push_back({b, Summarise(std::move(outcomes), std::move(index))});
  }
  out.pooled = Summarise(std::move(all), std::move(all_index));
  double worst_recall = 2, worst_fp = -1;
  for (const auto& [b, m] : out.buildings) {
    if (m.Recall() < worst_recall) worst_recall = m.Recall(), out.worst_recall = b;
    if (m.FalsePositivesPerItem() > worst_fp)
      worst_fp = m.FalsePositivesPerItem(), out.worst_false_positives = b;
  }
  return out;
}

}  // namespace lintel
