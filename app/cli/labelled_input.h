// The labelled set that `tune` and `train` work on, from the command line (YOLO images, a
// video's labels, a stills file, a suite of buildings, a sim: scene), and the items they may
// use and those they are judged on (--split, --leave-out).
#pragma once

#include <optional>
#include <string>

#include "app/cli/cli_args.h"
#include "core/metrics/labelled_set.h"
#include "core/metrics/set_metrics.h"

namespace lintel {

// Prints the loading progress (unless --quiet) and any skipped set or item to stderr.
std::optional<LabelledSet> LoadLabelledInput(const GlobalArgs& global, const LabelledArgs& set,
                                             const SplitArgs& split, std::string* error);

// Every item is used and none judged, unless --split or --leave-out says otherwise. nullopt
// with *error for a --building or --leave-out that the set does not hold, or nothing left to
// use or to judge.
std::optional<ItemSplit> ChooseItems(const LabelledArgs& set_args, const SplitArgs& split,
                                     const LabelledSet& set, std::string* error);

// "## Judged on N items never used" and a table: per building (and all), recall, false
// positives per item and F1, before and after.
std::string JudgedTable(const LabelledSet& set, const std::vector<int>& judge,
                        const DetectorParams& before, const DetectorParams& after,
                        const EvalRules& rules, nlohmann::json* summary = nullptr);

}  // namespace lintel
