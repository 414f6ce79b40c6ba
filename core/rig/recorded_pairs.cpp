#include "core/rig/recorded_pairs.h"

#include <optional>

namespace lintel::loop {

std::vector<LaserPair> RecordedPairs(RecordingReader& reader, double settle_ms, double max_gap_s,
                                     std::string* error) {
  std::vector<LaserPair> pairs;
  // The bench asks for the laser-on frame exactly settle_ms after the report, so the two times
  // can differ from settle_ms by a rounding of the clock: a microsecond of slack keeps such a
  // pair (the taker kept it) without accepting any frame that was exposed too early.
  constexpr double kClockSlackS = 1e-6;
  const double settle_s = settle_ms / 1000 - kClockSlackS;
  bool on = false, used = false;
  double on_since = -1e9, last_on = -1e9;
  std::optional<CameraFrame> off;
  for (;;) {
    std::string e;
    auto record = reader.Next(&e);
    if (!record) {
      if (!e.empty()) *error = e;
      break;
    }
    const StepInput* step = std::get_if<StepInput>(&*record);
    if (!step) continue;  // a packet
    const bool now_on = step->devices.laser_on == std::optional<bool>(true);
    if (now_on && !on) {
      on_since = step->now_s;
      used = false;
    }
    on = now_on;
    if (on) last_on = step->now_s;
    if (!step->frame) continue;
    const CameraFrame& f = *step->frame;
    if (!on && f.time_s - last_on >= settle_s) {
      off = f;
    } else if (on && !used && off && f.time_s - on_since >= settle_s &&
               f.time_s - off->time_s <= max_gap_s) {
      LaserPair p;
      p.off = *off;
      p.on = f;
      p.serial = int(pairs.size()) + 1;
      pairs.push_back(std::move(p));
      used = true;
      off.reset();
    }
  }
  return pairs;
}

}  // namespace lintel::loop
