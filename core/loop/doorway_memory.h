// Doorways already announced on this approach, in the chair's frame (x left, z ahead, m),
// followed between sightings by the chair's usual speed. A verified doorway that matches
// one is the same doorway: it is announced again only when its direction or distance class
// changes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/devices/glove_patterns.h"
#include "core/params/params.h"

namespace lintel::loop {

struct Doorway {
  int id = 0;
  double x = 0, z = 0;  // where it was last measured, chair frame, m
  double seen_s = 0;
  std::optional<devices::Direction> announced_direction;
  std::string announced_class;  // "" until announced
  int announcements = 0;
  bool Said(devices::Direction d, const std::string& cls) const {
    return announced_direction == d && announced_class == cls;
  }
};

const char* DistanceClass(double distance_m, const LoopParams& p);  // near, mid, far

class DoorwayMemory {
 public:
  // The doorway at (distance, bearing) now: an existing one (moved to its new position) or a
  // new one.
  Doorway& Observe(double distance_m, double bearing_deg, double now_s, const LoopParams& p);
  void Forget(double now_s, const LoopParams& p);  // doorways passed or long unseen
  Doorway* Find(int id);
  const std::vector<Doorway>& doorways() const { return doorways_; }

 private:
  std::vector<Doorway> doorways_;
  int next_id_ = 1;
};

}  // namespace lintel::loop
