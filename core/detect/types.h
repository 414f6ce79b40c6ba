// Value types shared by the detector stages: segments, doorway candidates, timings.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lintel {

// A line segment in working-image pixels. For vertical segments `a` is the bottom end
// (larger y) and `b` the top end; for horizontal ones `a` is the left end and `b` the right.
struct Segment {
  cv::Point2f a;
  cv::Point2f b;

  float Length() const { return static_cast<float>(cv::norm(b - a)); }
  bool operator==(const Segment&) const = default;
};
using Segments = std::vector<Segment>;

// The evidence behind a candidate's score, each part in [0, 1] (see candidate_score.h).
struct ScoreParts {
  float jamb_length = 0;   // how much of the door's height the jambs cover
  float straightness = 0;  // share of each jamb's rows with its edge within 1 px of the line
  float coverage = 0;      // share of the lintel's columns with a horizontal edge on the line
  float corners = 0;       // 1 - the gap between lintel edge and jamb tops / corner distance
  float edges = 0;         // mean edge strength along jambs and lintel, against a strong edge
  float aspect = 0;        // closeness of height / width to a door's (1 at score.aspect_ideal)
  bool border = false;     // one jamb is the image border (its evidence is the lintel's)
};

// Two jambs joined by a lintel, in working-image pixels.
struct DoorCandidate {
  Segment left_jamb;   // a = bottom, b = top
  Segment right_jamb;  // a = bottom, b = top
  Segment lintel;      // a = left, b = right
  cv::Rect2f bbox;     // tops of the jambs / lintel down to the lower jamb bottom
  float score = 0.f;   // evidence in [0, 1]: higher is more door-like
  ScoreParts parts;
  // Which cue proposed it: jambs joined by a lintel edge, or a dark leaf between two jambs
  // (leaf_match.h). Shown to the user so a false doorway can be traced to its cue.
  enum class Cue { kLintel, kLeaf, kPair } cue = Cue::kLintel;
};
using DoorCandidates = std::vector<DoorCandidate>;

// One stage's name and its wall-clock time in milliseconds.
struct StageTime {
  std::string stage;
  double ms = 0.0;
};

}  // namespace lintel
