#include "core/simlab/loop_score.h"

#include <cmath>

#include "core/util/angles.h"

namespace lintel {

namespace {
constexpr double kPassM = 3.0;   // "the doorways the chair passes within 3 m"
constexpr double kMatchM = 0.7;  // an announcement this close to an opening is about it
}  // namespace

void LoopScorer::OnFrame(const sim::FrameTruth& t) {
  if (t.frame < last_frame_) ++lap_;  // the path started again: a new approach
  last_frame_ = t.frame;
  truth_by_frame_[t.frame] = t;
  if (truth_by_frame_.size() > 600) truth_by_frame_.erase(truth_by_frame_.begin());
  for (const auto& o : t.objects) {
    if (o.kind != sim::ObjectKind::kDoor) continue;
    auto key = std::make_pair(lap_, o.index);
    auto it = min_distance_.find(key);
    if (it == min_distance_.end() || o.distance_m < it->second) min_distance_[key] = o.distance_m;
    door_info_[o.index] = {o.label, o.width_m};
  }
}

LoopScorer::Match LoopScorer::Find(const loop::Announcement& a) const {
  Match m;
  // Where the loop measured it, against the truth of the frame it measured in.
  auto it = truth_by_frame_.find(a.measured_frame);
  if (it == truth_by_frame_.end()) return m;
  const sim::FrameTruth& t = it->second;
  const double ax = a.measured_distance_m * std::sin(DegToRad(a.measured_bearing_deg));
  const double az = a.measured_distance_m * std::cos(DegToRad(a.measured_bearing_deg));
  double best = kMatchM;
  for (const auto& o : t.objects) {
    if (o.kind != sim::ObjectKind::kDoor && o.kind != sim::ObjectKind::kTrap) continue;
    const double b = o.bearing_deg + t.rig.pan_deg;  // camera frame to the chair's
    const double ox = o.distance_m * std::sin(DegToRad(b)),
                 oz = o.distance_m * std::cos(DegToRad(b));
    const double d = std::hypot(ax - ox, az - oz);
    if (d < best) {
      best = d;
      m.kind = o.kind == sim::ObjectKind::kDoor ? 0 : 1;
      m.index = o.index;
      m.label = o.label;
      m.left = b > 0;
    }
  }
  return m;
}

std::string LoopScorer::Describe(const loop::Announcement& a) const {
  const Match m = Find(a);
  return m.kind < 0 ? "MATCHES NO DOORWAY" : (m.kind == 1 ? "TRAP " : "") + m.label;
}

void LoopScorer::OnAnnouncement(const loop::Announcement& a) {
  const Match m = Find(a);
  if (m.kind < 0) {
    ++score_.false_announcements;
    return;
  }
  if (m.kind == 1) {
    ++score_.trap_announcements;
    return;
  }
  if (m.left != (a.bearing_deg > 0)) ++score_.wrong_side;
  auto& said = announced_[{lap_, m.index}];
  const std::string cls = std::string(devices::DirectionName(a.direction)) + "/" + a.distance_class;
  if (said.count(cls))
    ++score_.duplicate_announcements;
  else if (!said.empty())
    ++score_.repeat_announcements;
  said.insert(cls);
}

LoopScore LoopScorer::Finish() const {
  LoopScore s = score_;
  for (const auto& [key, d] : min_distance_) {
    if (d > kPassM) continue;
    const auto& [label, width] = door_info_.at(key.second);
    if (width < min_width_ || width > max_width_) {
      ++s.doors_other_width;
      continue;
    }
    ++s.doors_passed;
    if (announced_.count(key))
      ++s.doors_announced;
    else
      s.missed.push_back(label +
                         (key.first ? " (pass " + std::to_string(key.first + 1) + ")" : ""));
  }
  return s;
}

}  // namespace lintel
