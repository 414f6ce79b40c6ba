#include "core/loop/doorway_memory.h"

#include <algorithm>
#include <cmath>

#include "core/util/angles.h"

namespace lintel::loop {

namespace {
constexpr double kMatchX = 0.5;    // m: the same wall position, across the corridor
constexpr double kMatchZ = 0.8;    // m: along it, after following it by the chair's speed
constexpr double kForgetS = 20;    // s unseen
constexpr double kPassedZ = -1.0;  // m: behind the chair
}  // namespace

const char* DistanceClass(double d, const LoopParams& p) {
  return d < p.near_m ? "near" : d < p.far_m ? "mid" : "far";
}

Doorway& DoorwayMemory::Observe(double distance_m, double bearing_deg, double now_s,
                                const LoopParams& p) {
  const double x = distance_m * std::sin(DegToRad(bearing_deg));
  const double z = distance_m * std::cos(DegToRad(bearing_deg));
  Doorway* best = nullptr;
  double best_err = 1e9;
  for (Doorway& d : doorways_) {
    const double predicted_z = d.z - p.chair_speed * (now_s - d.seen_s);
    const double ex = std::abs(x - d.x), ez = std::abs(z - predicted_z);
    if ((x > 0) != (d.x > 0) || ex > kMatchX || ez > kMatchZ) continue;
    const double err = ex + ez;
    if (err < best_err) best_err = err, best = &d;
  }
  if (!best) {
    doorways_.push_back({next_id_++, x, z, now_s, std::nullopt, "", 0});
    return doorways_.back();
  }
  best->x = x;
  best->z = z;
  best->seen_s = now_s;
  return *best;
}

Doorway* DoorwayMemory::Find(int id) {
  for (Doorway& d : doorways_)
    if (d.id == id) return &d;
  return nullptr;
}

void DoorwayMemory::Forget(double now_s, const LoopParams& p) {
  doorways_.erase(std::remove_if(doorways_.begin(), doorways_.end(),
                                 [&](const Doorway& d) {
                                   const double z = d.z - p.chair_speed * (now_s - d.seen_s);
                                   return now_s - d.seen_s > kForgetS || z < kPassedZ;
                                 }),
                  doorways_.end());
}

}  // namespace lintel::loop
