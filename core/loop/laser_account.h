// The laser's on-time as the controller reports it, not as the host believes: the duty cycle
// over any window, the longest time on, and whether it is known to be off. While the link is
// down (or the state unknown after a reconnect) a laser last seen on counts as on until its
// lease has run out, because only the lease is sure to have switched it off. Pure arithmetic
// over the times passed in; the runner feeds it every tick.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace lintel::loop {

class LaserAccount {
 public:
  // lease_s: the controller's lease (devices.safety.laser_lease_ms); window_s: loop.duty_window_s.
  LaserAccount(double start_s, double lease_s, double window_s);

  // One observation: is the link up, and the laser state the controller last reported on it
  // (nullopt: nothing reported yet on this link).
  void Observe(double now_s, bool link_ok, std::optional<bool> reported_on);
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
  double on_since_s_ = -1;       // < 0: off
  bool last_known_on_ = false;   // the last state the controller reported
  double unknown_since_s_ = -1;  // when the state stopped being known (link down)
  bool known_off_ = false;
  std::vector<std::pair<double, double>> spans_;
};

}  // namespace lintel::loop
