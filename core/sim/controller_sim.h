// The main controller as a model: it takes command packets, slews the pan/tilt servos at a
// finite rate within their mechanical limits, switches the laser after a delay, and reports
// servo positions, laser state, 9 sonar ranges (cast in the world from the chair's pose),
// gyroscope and accelerometer at a fixed rate. Time is passed in, so it is deterministic and
// testable without a clock; DeviceServer puts it on a pseudo-terminal. Its laser obeys the
// lease exactly as the firmware must (protocol::PacketType::kLaserLease): on only while
// "Laser 1" packets keep coming, off by itself the moment the lease runs out or the host goes.
// A hardware watchdog stands behind the firmware: a main loop that stops (a hang, a frozen
// process here) for watchdog_s resets the microcontroller, and the laser's driver is off
// through the reset, so its light ends then even though no code runs (LaserLit).
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "core/protocol/controller_protocol.h"
#include "core/sim/link.h"
#include "core/sim/world.h"

namespace lintel::sim {

struct ControllerSimParams {
  double slew_deg_s = 90;         // servo speed under load
  double laser_delay_s = 0.030;   // from command to light (driver and diode warm-up)
  double report_period_s = 0.05;  // 20 Hz sensor and position reports
  // Mechanical limits in protocol degrees (pan 180 / tilt 90 = straight ahead, level).
  double pan_min = 90, pan_max = 270, tilt_min = 60, tilt_max = 120;
  double sonar_height_m = 0.40;
  // The hardware watchdog: a main loop (Advance) silent this long resets the controller, laser
  // off and the lease back to its default. Shorter than the default lease, so a hung
  // controller is dark sooner than a hung host; long enough that a simulator thread the
  // machine's load delays (it runs every 5 ms) is not reset for it.
  double watchdog_s = 0.2;
};

using protocol::kSonarBearingDeg;  // the sonars' bearings, shared with the host

class ControllerSim {
 public:
  ControllerSim(const World& world, const ControllerSimParams& params, unsigned seed = 1);

  void Receive(std::span<const uint8_t> bytes, double now_s);
  // Moves the servos and laser to `now_s`; returns the bytes the controller sends.
  std::vector<uint8_t> Advance(double now_s);
  void SetChair(const LinkChair& chair) { chair_ = chair; }
  LinkRig Rig() const;  // pan/tilt relative to straight ahead, for the renderer

  // Sonar range in cm (645 = no echo) for sonar `i` from the current chair pose.
  int SonarCm(int i) const;
  double pan() const { return pan_; }  // protocol degrees
  double tilt() const { return tilt_; }
  bool laser_on() const { return laser_; }  // as the firmware last set it
  // Whether the laser gives light at now_s: as set, unless the watchdog has cut it since the
  // last Advance (the firmware stopped running).
  bool LaserLit(double now_s) const;
  // Until when the light lasts if nothing runs again (for the camera in another process).
  double LitUntil() const;
  // Every span the laser was lit (on, off; off < 0 while lit), exact to the switch, the lease's
  // expiry or the watchdog's reset.
  const std::vector<std::pair<double, double>>& lit_spans() const { return lit_spans_; }
  int watchdog_resets() const { return watchdog_resets_; }
  double lease_s() const { return lease_s_; }
  int lease_expiries() const { return lease_expiries_; }  // times the lease switched it off
  // The host's line went away (cable out, port closed): the laser goes off at once.
  void HostGone(double now_s);
  const protocol::StreamParser& parser() const { return parser_; }
  int rejected_commands() const { return rejected_; }
  // Fault injection: a laser that gives no light (a failed diode or driver): dark from now,
  // whatever it is told, and reported so; commands still renew the lease.
  void set_laser_dead(bool dead, double now_s);

 private:
  void Apply(const protocol::Packet& p, double now_s);
  void Report(std::vector<uint8_t>* out);
  void SetLit(bool on, double at_s);

  const World& world_;
  ControllerSimParams params_;
  protocol::StreamParser parser_;
  std::mt19937 rng_;
  LinkChair chair_;
  double pan_ = 180, tilt_ = 90, pan_target_ = 180, tilt_target_ = 90, pan_rate_ = 0;
  bool laser_ = false, laser_target_ = false, laser_dead_ = false;
  double laser_switch_at_ = -1;
  double lease_s_ = protocol::kLeaseDefaultMs / 1000.0;
  double pending_lease_s_ = -1;     // a longer lease told while lit: in force from the next off
  double last_on_packet_s_ = -1e9;  // the last "Laser 1" received
  int lease_expiries_ = 0;
  int watchdog_resets_ = 0;
  std::vector<std::pair<double, double>> lit_spans_;
  std::vector<uint8_t> replies_;  // answers to commands, sent with the next Advance
  double last_ = -1, next_report_ = 0;
  int rejected_ = 0;
};

}  // namespace lintel::sim
