// Loading tune's and train's labelled set, choosing its items, judging on the rest.
#include "app/cli/labelled_input.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/progress.h"
#include "core/metrics/suite.h"

namespace lintel {

std::optional<LabelledSet> LoadLabelledInput(const GlobalArgs& g, const LabelledArgs& o,
                                             const SplitArgs& split, std::string* error) {
  Progress loading(0, !g.quiet, o.images_dir.empty() ? "frames loaded" : "images loaded");
  WorkControl control;
  control.progress = [&](int done, int) { loading.Update(done); };
  std::error_code ec;
  if (!o.suite_file.empty()) {
    // Several buildings: each item keeps its building, so folds and figures go by building.
    const auto suite = LoadSuite(o.suite_file, error);
    if (!suite) return std::nullopt;
    const SuiteData data = LoadSuiteData(*suite, g.frame_fit, control);
    for (const std::string& s : data.skipped) std::cerr << "lintel: " << s << "\n";
    if (data.sets.empty()) {
      *error = o.suite_file + ": no set could be loaded here";
      return std::nullopt;
    }
    return MergeSuite(data);
  }
  if (!o.stills_file.empty())
    return LoadStillsSet(o.stills_file, o.images_dir, g.frame_fit, control, error);
  if (o.images_dir.empty() && !o.labels_dir.empty() &&
      std::filesystem::is_regular_file(o.labels_dir, ec))
    return LoadVideoSet(g.source, o.labels_dir, g.frame_fit, o.frames_first, o.frames_last, control,
                        error);
  if (o.images_dir.empty())
    return LoadSimSet(g.source, g.sim, o.max_frames, split.stride, control, error);
  return LoadImageSet(o.images_dir, o.labels_dir, g.frame_fit, control, error);
}

namespace {
int GroupNamed(const LabelledSet& set, const std::string& name, const char* flag,
               std::string* error) {
  for (size_t g = 0; g < set.groups.size(); ++g)
    if (set.groups[g] == name) return int(g);
  std::string known;
  for (const std::string& g : set.groups) known += (known.empty() ? "" : ", ") + g;
  *error = std::string(flag) + " " + name + ": no such building in the set (" +
           (known.empty() ? std::string("it has none") : known) + ")";
  return -1;
}
}  // namespace

std::optional<ItemSplit> ChooseItems(const LabelledArgs& o, const SplitArgs& split,
                                     const LabelledSet& set, std::string* error) {
  ItemSplit s;
  if (!o.leave_out.empty()) {
    const int g = GroupNamed(set, o.leave_out, "--leave-out", error);
    if (g < 0) return std::nullopt;
    for (size_t i = 0; i < set.items.size(); ++i)
      (set.items[i].group == g ? s.judge : s.train).push_back(int(i));
  } else if (split.split > 0) {
    int only = -1;
    if (!split.own_building.empty() &&
        (only = GroupNamed(set, split.own_building, "--building", error)) < 0)
      return std::nullopt;
    s = SplitItems(set, split.split, only);
  } else {
    for (size_t i = 0; i < set.items.size(); ++i) s.train.push_back(int(i));
  }
  if (s.train.empty() || ((split.split > 0 || !o.leave_out.empty()) && s.judge.empty())) {
    *error = "nothing left to " + std::string(s.train.empty() ? "use" : "judge on") + " in " +
             set.Description();
    return std::nullopt;
  }
  return s;
}

std::string JudgedTable(const LabelledSet& set, const std::vector<int>& judge,
                        const DetectorParams& before, const DetectorParams& after,
                        const EvalRules& rules, nlohmann::json* summary) {
  const SetMetrics b = EvaluateSet(set, before, rules, &judge);
  const SetMetrics a = EvaluateSet(set, after, rules, &judge);
  std::vector<std::pair<std::string, std::pair<SetMetrics, SetMetrics>>> rows;
  if (set.groups.size() >= 2) {
    const auto gb = GroupMetrics(set, b), ga = GroupMetrics(set, a);
    for (size_t g = 0; g < set.groups.size(); ++g)
      if (gb[g].items) rows.push_back({set.groups[g], {gb[g], ga[g]}});
  }
  rows.push_back({rows.empty() ? std::string("all") : std::string("pooled"), {b, a}});
  std::string out = "\n## Judged on " + std::to_string(judge.size()) +
                    " items never searched or trained on\n\n"
                    "| building | items | doors | recall before | FP/item before | F1 before | "
                    "recall after | FP/item after | F1 after |\n"
                    "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [name, m] : rows) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "| %s | %d | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(),
                  m.first.items, m.first.doors, m.first.Recall(), m.first.FalsePositivesPerItem(),
                  m.first.F1(), m.second.Recall(), m.second.FalsePositivesPerItem(), m.second.F1());
    out += line;
    j.push_back({{"building", name},
                 {"items", m.first.items},
                 {"doors", m.first.doors},
                 {"before",
                  {{"recall", m.first.Recall()},
                   {"false_positives_per_item", m.first.FalsePositivesPerItem()},
                   {"f1", m.first.F1()}}},
                 {"after",
                  {{"recall", m.second.Recall()},
                   {"false_positives_per_item", m.second.FalsePositivesPerItem()},
                   {"f1", m.second.F1()}}}});
  }
  if (summary) *summary = j;
  return out;
}

}  // namespace lintel
