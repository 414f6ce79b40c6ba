// A suite: labelled sets from several buildings, each tagged with its building, scored one
// building at a time so that the worst building is seen, not only the pooled figure:
//
//   {"lintel_suite_version": 1,
//    "defaults": {"LINTEL_BUILDINGS": "../../../buildings"},     relative to this file
//    "sets": [
//      {"building": "c270_2", "video": "${LINTEL_CORRIDOR_VIDEO}",
//       "labels": "${LINTEL_SHARED_DATA}/corridor-c270_2/labels-dev.jsonl", "frames": [0, 239]},
//      {"building": "DoorDetect", "images": "${LINTEL_SHARED_DATA}/doors/images",
//       "yolo": "${LINTEL_SHARED_DATA}/doors/labels"},
//      {"building": "UC Santa Cruz", "stills": "ucsc.stills.jsonl",
//       "images": "${LINTEL_BUILDINGS}/ucsc", "every": 1}]}
//
// ${NAME} is the environment's NAME, else the suite's default for it; a relative path is
// relative to the suite file. Every kind is scored alike: near (at least 150 of 480 rows of
// the image's height) and fully visible doors must be found, a match on any other labelled
// door counts neither way, anything else is a false positive. A YOLO set (door leaves, class
// 0; cabinets 2 and fridges 3 as distractors) gets near from the box's height and "fully
// visible" when the box does not touch the image's border. A set whose files are not here
// is skipped with the reason, never silently.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/metrics/labelled_set.h"
#include "core/metrics/set_metrics.h"

namespace lintel {

struct SuiteSet {
  enum class Kind { kVideo, kImages, kStills } kind = Kind::kStills;
  std::string building;
  std::string source;        // the video, or the images folder
  std::string labels;        // video or stills labels file, or the YOLO folder
  int first = 0, last = -1;  // video frames scored
  int every = 1;             // every N-th image only (a large photo collection, for speed)
};

struct Suite {
  std::string path;
  std::vector<SuiteSet> sets;
  std::vector<std::string> Buildings() const;  // in order of first appearance
};

std::optional<Suite> LoadSuite(const std::string& path, std::string* error);

// The sets in memory, each tagged with its building; sets that could not be loaded here (a
// missing video, images not fetched) are in `skipped` with the reason.
struct SuiteData {
  struct Set {
    std::string building;
    LabelledSet set;
  };
  std::vector<Set> sets;
  std::vector<std::string> skipped;
  std::vector<std::string> problems;  // items skipped inside loaded sets
  std::vector<std::string> Buildings() const;
  // Every item of one building (or of all but one), as (set, item) pairs.
  std::vector<std::pair<size_t, size_t>> Items(const std::string& building, bool except) const;
};

SuiteData LoadSuiteData(const Suite& suite, FrameFit fit, const WorkControl& control);

// One set of every item, each item's group its building (LabelledSet::groups): what the tuner
// and the metrics panel take, scored building by building.
LabelledSet MergeSuite(const SuiteData& data);

// Per building, worst and pooled.
struct SuiteMetrics {
  std::vector<std::pair<std::string, SetMetrics>> buildings;
  SetMetrics pooled;
  // The building with the lowest recall, and the one with the most false positives per item.
  std::string worst_recall, worst_false_positives;
};

// `only`: score just these buildings (empty: all).
SuiteMetrics EvaluateSuite(const SuiteData& data, const DetectorParams& params,
                           const EvalRules& rules, const std::vector<std::string>& only = {});

// The YOLO labels of an image set as doors and distractors scored like every other kind.
void YoloToDoorLabels(LabelledItem* item);

}  // namespace lintel
