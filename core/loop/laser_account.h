// The laser's on-time as the controller reports it, not as the host believes: the duty cycle
// over any window, the longest time on, and whether it is known to be off. A laser reported
// on stays on at most one lease past the last thing that could have renewed it (the report
// itself, or the host's last "Laser 1"): whatever happens meanwhile (the link down, the
// reports stopped, the host itself stopped for seconds) the controller's lease, and its
// watchdog, switched it off by then. So a gap in the evidence is bounded by the lease, never
// counted whole, and never counted as off before the lease allows. Pure arithmetic over the
// times passed in; the runner feeds it every tick.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "core/devices/controller.h"

namespace lintel::loop {

class LaserAccount {
 public:
  // lease_s: the controller's lease (devices.safety.laser_lease_ms); window_s: loop.duty_window_s.
  LaserAccount(double start_s, double lease_s, double window_s);

  struct Evidence {
    bool link_ok = false;
    std::optional<bool> reported_on;  // the controller's last report on this link (none yet)
    double reported_s = -1e9;         // when that report came
    double renewed_s = -1e9;          // the host's last "Laser 1" that was written
  };
  void Observe(double now_s, const Evidence& e);
  static Evidence EvidenceOf(const devices::Controller& controller);
  // Closes an open span at `now_s` (the end of the run).
  void Finish(double now_s);

  // Whether the laser counts as on now.
  bool on() const { return on_since_s_ >= 0; }
  // Known off: the controller itself reported off over a live link.
  bool known_off() const { return known_off_; }
  double on_total_s() const;
  double longest_on_s() const;
  // The largest share of any window of window_s that the laser was on. Outside the run the
  // laser is off (confirmed at the end), so a run shorter than the window is divided by the
  // window, not by its own length.
  double duty_max() const;
  const std::vector<std::pair<double, double>>& spans() const { return spans_; }

 private:
  double lease_s_, window_s_;
  double end_s_;
  double on_since_s_ = -1;      // < 0: off
  bool last_known_on_ = false;  // the last state the controller reported
  double reported_s_ = -1e9;    // when it reported last
  bool known_off_ = false;
  std::vector<std::pair<double, double>> spans_;
};

}  // namespace lintel::loop
