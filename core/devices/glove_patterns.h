// The glove's built-in vocabulary. Tactor index = row * 3 + column (glove_protocol.h): row 0
// towards the fingers (ahead), column 0 on the thumb side of the right hand (left). A
// direction is a sweep that moves across the hand towards it; distance is a pulse whose
// rate rises as the doorway nears; "verified" is all nine twice; an obstacle is one outer
// tactor, the one pointing at it.
#pragma once

#include <string>
#include <vector>

#include "core/protocol/glove_protocol.h"

namespace lintel::devices {

enum class Direction { kAhead, kLeft, kRight, kAheadLeft, kAheadRight, kBehindLeft, kBehindRight };
const char* DirectionName(Direction d);  // "ahead", "left", ...

// Bearing in degrees (0 ahead, positive to the left, as the sonars) to the nearest direction
// a doorway can be announced in.
Direction DirectionOfBearing(double bearing_deg);

inline constexpr uint8_t kGloveFull = 255;

protocol::GlovePattern DirectionSweep(Direction d, int step_ms = 120);
// Pulses of the centre tactor: period 1000 ms at 5 m and beyond, falling linearly to 200 ms
// at 0.5 m and closer, for about `total_ms`.
protocol::GlovePattern DistancePulse(double distance_m, int total_ms = 1600);
int PulsePeriodMs(double distance_m);
protocol::GlovePattern DoorwayVerified();
// The outer tactor nearest the obstacle's bearing (degrees, 0 ahead, positive left).
protocol::GlovePattern Obstacle(double bearing_deg);
int OuterTactorForBearing(double bearing_deg);

// What a verified doorway feels like: its direction's sweep, then two pulses at the rate
// of its distance.
protocol::GlovePattern DoorwayAnnouncement(Direction d, double distance_m);

struct NamedPattern {
  std::string name;  // "direction left", "distance 1 m", ...
  std::string description;
  protocol::GlovePattern pattern;
};
std::vector<NamedPattern> BuiltinPatterns();

}  // namespace lintel::devices
