// One thing to say: a doorway's news or a safety message, with when it was decided and until
// when it is still worth saying.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/speech/phrases.h"

namespace lintel::speech {

enum class Priority { kDoorway = 0, kSafety = 1 };  // safety first

struct Utterance {
  uint64_t id = 0;  // given by the channel, in order of offer
  Priority priority = Priority::kDoorway;
  double decided_s = 0;  // when the loop decided it: the latency runs from here
  // kDoorway: the doorway, where it was at decided_s, and the chair's speed to follow it (the
  // phrase is made when it begins, from where the doorway is then).
  std::optional<int> doorway;
  DoorwayNews news;
  double chair_speed = 0;  // m/s
  // kSafety.
  SafetyMessage safety = SafetyMessage::kLaserFault;

  // Where the doorway is at now_s (distance and bearing followed at chair_speed; the bearing's
  // sideways offset kept): the news as it would be said then.
  DoorwayNews NewsAt(double now_s) const;
  // The doorway has been passed (it is no longer ahead) by now_s.
  bool PassedBy(double now_s) const;
};

}  // namespace lintel::speech
