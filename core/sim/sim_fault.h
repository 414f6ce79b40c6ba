// Faults of the simulated devices and camera, scheduled on a run (`loop --sim-fault
// KIND@START[+DURATION]`), for the loop's fault handling to be exercised end to end.
#pragma once

#include <optional>
#include <string>

namespace lintel::sim {

enum class SimFaultKind {
  kUnplug,      // the controller's pty removed, then plugged back after DURATION
  kStall,       // the camera delivers nothing for DURATION (applied to the frame grabber)
  kNoise,       // line noise on the controller's line towards the host
  kLaserDead,   // the laser gives no light for DURATION
  kLaserForge,  // a "laser on" the host never sent arrives at the controller
};
std::optional<SimFaultKind> SimFaultFromString(const std::string& name);
const char* ToString(SimFaultKind kind);  // "unplug", ... as on the command line

struct SimFault {
  SimFaultKind kind = SimFaultKind::kUnplug;
  double start_s = 0, duration_s = 0;  // seconds from the run's start
};
// "KIND@START[+DURATION]"; nullopt with *error saying what is wrong, naming the text.
std::optional<SimFault> ParseSimFault(const std::string& text, std::string* error);

}  // namespace lintel::sim
