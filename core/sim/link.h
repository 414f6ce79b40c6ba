// Shared state between the simulated devices (pan/tilt, laser) and the simulated camera
// (the chair's pose), in a small memory-mapped file so that the device simulator can run in
// its own process, exactly as real hardware would, while still steering what the camera sees.
#pragma once

#include <memory>
#include <string>

namespace lintel::sim {

// The clock both sides of the link read (std::chrono::steady_clock, CLOCK_MONOTONIC), seconds.
double SteadyNowS();

struct LinkRig {
  double pan_deg = 0, tilt_deg = 0;  // relative to the chair: left and up positive
  double pan_rate_deg_s = 0;         // while the servo slews (motion blur)
  bool laser_on = false;
  // The laser's light ends then (steady-clock seconds) unless published again: the controller's
  // watchdog cuts it when its firmware stops, and a camera must not see a stripe after that.
  double laser_until_s = 1e300;
  bool LaserLitAt(double steady_s) const { return laser_on && steady_s <= laser_until_s; }
};

struct LinkChair {
  double x = 0, z = 0, yaw_deg = 0, time_s = 0;
  int frame = -1;  // -1: no camera has published yet
};

class Link {
 public:
  // Maps DIR/link.bin, creating it (and DIR) when `create`; nullptr with *error otherwise.
  static std::unique_ptr<Link> Open(const std::string& dir, bool create, std::string* error);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  void PublishRig(const LinkRig& rig);
  LinkRig Rig() const;
  void PublishChair(const LinkChair& chair);
  LinkChair Chair() const;
  const std::string& path() const { return path_; }

 private:
  Link() = default;
  struct Shared;
  Shared* shared_ = nullptr;
  std::string path_;
};

}  // namespace lintel::sim
