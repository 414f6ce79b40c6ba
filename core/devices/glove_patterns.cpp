#include "core/devices/glove_patterns.h"

#include <algorithm>
#include <cmath>

namespace lintel::devices {
namespace {

protocol::GloveFrame Frame(const std::vector<int>& tactors, int ms, uint8_t level = kGloveFull) {
  protocol::GloveFrame f;
  for (int t : tactors) f.intensity[size_t(t)] = level;
  f.duration_ms = ms;
  return f;
}

double Wrap180(double deg) {
  deg = std::fmod(deg + 180.0, 360.0);
  if (deg < 0) deg += 360.0;
  return deg - 180.0;
}

}  // namespace

const char* DirectionName(Direction d) {
  switch (d) {
    case Direction::kAhead:
      return "ahead";
    case Direction::kLeft:
      return "left";
    case Direction::kRight:
      return "right";
    case Direction::kAheadLeft:
      return "ahead-left";
    case Direction::kAheadRight:
      return "ahead-right";
    case Direction::kBehindLeft:
      return "behind-left";
    case Direction::kBehindRight:
      return "behind-right";
  }
  return "?";
}

Direction DirectionOfBearing(double bearing_deg) {
  const double b = Wrap180(bearing_deg);
  const double a = std::abs(b);
  const bool left = b > 0;
  if (a < 22.5) return Direction::kAhead;
  if (a < 67.5) return left ? Direction::kAheadLeft : Direction::kAheadRight;
  if (a < 112.5) return left ? Direction::kLeft : Direction::kRight;
  return left ? Direction::kBehindLeft : Direction::kBehindRight;
}

protocol::GlovePattern DirectionSweep(Direction d, int step_ms) {
  // Three steps, each a line of tactors, moving towards the direction.
  std::vector<std::vector<int>> steps;
  switch (d) {
    case Direction::kAhead:
      steps = {{6, 7, 8}, {3, 4, 5}, {0, 1, 2}};
      break;
    case Direction::kLeft:
      steps = {{2, 5, 8}, {1, 4, 7}, {0, 3, 6}};
      break;
    case Direction::kRight:
      steps = {{0, 3, 6}, {1, 4, 7}, {2, 5, 8}};
      break;
    case Direction::kAheadLeft:
      steps = {{8}, {4, 5, 7}, {0, 1, 3}};
      break;
    case Direction::kAheadRight:
      steps = {{6}, {3, 4, 7}, {1, 2, 5}};
      break;
    case Direction::kBehindLeft:
      steps = {{2}, {1, 4, 5}, {3, 6, 7}};
      break;
    case Direction::kBehindRight:
      steps = {{0}, {1, 3, 4}, {5, 7, 8}};
      break;
  }
  protocol::GlovePattern p;
  for (const auto& s : steps) p.frames.push_back(Frame(s, step_ms));
  p.frames.push_back(Frame({}, step_ms * 2));  // a gap, so repeats read as separate sweeps
  p.repeats = 2;
  return p;
}

int PulsePeriodMs(double distance_m) {
  const double t = std::clamp((distance_m - 0.5) / (5.0 - 0.5), 0.0, 1.0);
  return int(std::lround(200 + t * 800));
}

protocol::GlovePattern DistancePulse(double distance_m, int total_ms) {
  const int period = PulsePeriodMs(distance_m);
  protocol::GlovePattern p;
  p.frames = {Frame({4}, period * 2 / 5), Frame({}, period - period * 2 / 5)};
  p.repeats = std::clamp(total_ms / period, 1, 255);
  return p;
}

protocol::GlovePattern DoorwayAnnouncement(Direction d, double distance_m) {
  protocol::GlovePattern p = DirectionSweep(d, 100);
  p.frames.back().duration_ms = 150;  // the gap between sweep and pulses
  const int period = PulsePeriodMs(distance_m);
  for (int i = 0; i < 2; ++i) {
    p.frames.push_back(Frame({4}, period * 2 / 5));
    p.frames.push_back(Frame({}, period - period * 2 / 5));
  }
  p.repeats = 1;
  return p;
}

protocol::GlovePattern DoorwayVerified() {
  protocol::GlovePattern p;
  p.frames = {Frame({0, 1, 2, 3, 4, 5, 6, 7, 8}, 150), Frame({}, 100)};
  p.repeats = 2;
  return p;
}

int OuterTactorForBearing(double bearing_deg) {
  // The 8 outer tactors, every 45 degrees counter-clockwise (to the left) from ahead.
  static constexpr int kRing[8] = {1, 0, 3, 6, 7, 8, 5, 2};
  double b = std::fmod(bearing_deg, 360.0);
  if (b < 0) b += 360.0;
  return kRing[int(std::lround(b / 45.0)) % 8];
}

protocol::GlovePattern Obstacle(double bearing_deg) {
  protocol::GlovePattern p;
  p.frames = {Frame({OuterTactorForBearing(bearing_deg)}, 300), Frame({}, 150)};
  p.repeats = 2;
  return p;
}

std::vector<NamedPattern> BuiltinPatterns() {
  std::vector<NamedPattern> out;
  for (Direction d : {Direction::kAhead, Direction::kLeft, Direction::kRight, Direction::kAheadLeft,
                      Direction::kAheadRight, Direction::kBehindLeft, Direction::kBehindRight}) {
    out.push_back({std::string("direction ") + DirectionName(d),
                   std::string("a sweep across the hand towards ") + DirectionName(d),
                   DirectionSweep(d)});
  }
  for (double m : {4.0, 2.0, 1.0}) {
    out.push_back({"distance " + std::to_string(int(m)) + " m",
                   "centre pulses every " + std::to_string(PulsePeriodMs(m)) + " ms",
                   DistancePulse(m)});
  }
  out.push_back({"doorway verified", "all nine tactors, twice", DoorwayVerified()});
  const char* names[8] = {"ahead",  "ahead-left",   "left",  "behind-left",
                          "behind", "behind-right", "right", "ahead-right"};
  for (int i = 0; i < 8; ++i) {
    out.push_back({std::string("obstacle ") + names[i], "the outer tactor towards the obstacle",
                   Obstacle(45.0 * i)});
  }
  return out;
}

}  // namespace lintel::devices
