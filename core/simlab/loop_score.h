// Scores a closed-loop run on a sim: scene against its ground truth: which doorways the
// chair passed within 3 m, which of them were announced (once per approach, on the right
// side), and whether anything else was announced (a trap, or nothing at all).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/loop/doorway_loop.h"
#include "core/sim/truth.h"

namespace lintel {

struct LoopScore {
  int doors_passed = 0;     // within 3 m, width inside verify.min_width..max_width
  int doors_announced = 0;  // of those, announced at least once on that approach
  int wrong_side = 0;       // announcements whose side differs from the door's
  int trap_announcements = 0;
  int false_announcements = 0;      // matching no doorway at all
  int duplicate_announcements = 0;  // the same doorway, same direction and distance class again
  int repeat_announcements = 0;     // the same doorway again after its class changed (allowed)
  int doors_other_width = 0;        // passed, but wider or narrower than verification accepts
  std::vector<std::string> missed;
  double Recall() const { return doors_passed ? double(doors_announced) / doors_passed : 1.0; }
};

class LoopScorer {
 public:
  LoopScorer(double min_width, double max_width) : min_width_(min_width), max_width_(max_width) {}
  void OnFrame(const sim::FrameTruth& truth);
  void OnAnnouncement(const loop::Announcement& a);
  LoopScore Finish() const;
  std::string Describe(const loop::Announcement& a) const;  // what it matched in the truth

 private:
  struct Match {
    int kind = -1;  // -1 nothing, 0 door, 1 trap
    int index = -1;
    std::string label;
    bool left = false;
  };
  Match Find(const loop::Announcement& a) const;
  double min_width_, max_width_;
  int lap_ = 0, last_frame_ = -1;
  std::map<int, sim::FrameTruth> truth_by_frame_;            // the frames announcements point at
  std::map<std::pair<int, int>, double> min_distance_;       // (lap, door) -> m
  std::map<int, std::pair<std::string, double>> door_info_;  // door -> label, width
  std::map<std::pair<int, int>, std::set<std::string>> announced_;  // (lap, door) -> classes said
  LoopScore score_;
};

}  // namespace lintel
