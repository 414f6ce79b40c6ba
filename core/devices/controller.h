// The main controller as the host drives it, with safety interlocks that no caller can
// bypass: the laser switches itself off after a maximum on-time and whenever the link is
// closed or fails; it is held on only by a lease the host renews (the controller switches it
// off by itself when the renewals stop); a laser reported on that the host did not command is
// switched off and counted as a fault; pan and tilt commands are clamped to configured limits and
// sent at a limited rate with the latest value winning; an emergency stop turns the laser off and
// holds the servos where they are. Time is passed in (Tick), so the logic is deterministic;
// the byte link is a small interface (a POSIX tty here, Qt SerialPort in the app).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/protocol/controller_protocol.h"

namespace lintel::devices {

class Transport {
 public:
  virtual ~Transport() = default;
  virtual bool Write(std::span<const uint8_t> bytes) = 0;
  // Bytes that arrived, waiting up to timeout_ms for the first; empty on timeout or error.
  virtual std::vector<uint8_t> Read(int timeout_ms) = 0;
  virtual bool IsOpen() const = 0;
  virtual std::string error() const = 0;
};

// A serial device (or a pseudo-terminal) in raw mode at 115200 baud.
std::unique_ptr<Transport> OpenSerial(const std::string& path, std::string* error);

struct SafetyLimits {
  double laser_max_on_s = 2.0;        // the laser runs intermittently: power and heat
  double laser_lease_s = 0.25;        // the controller's own off-switch without renewals
  int pan_min = 90, pan_max = 270;    // protocol degrees (180 straight ahead)
  int tilt_min = 60, tilt_max = 120;  // (90 level)
  double servo_interval_s = 0.05;     // at most 20 servo commands a second
  bool operator==(const SafetyLimits&) const = default;
};

struct ControllerState {
  std::optional<int> pan, tilt;  // as last reported by the controller
  std::optional<bool> laser;     // as last reported
  std::array<std::optional<int>, protocol::kSonarCount> sonar_cm;
  std::optional<double> gyro_deg_s, accel_mm_s2;
  size_t garbage_bytes = 0, bad_packets = 0, packets = 0;  // over every link this controller had
  std::optional<int> lease_ms;     // the lease the controller says is in force
  size_t uncommanded_laser = 0;    // reports of a laser on that the host had not commanded
  size_t lease_faults = 0;         // replies of a lease other than the host's
  double laser_reported_s = -1e9;  // when the controller last reported its laser's state
};

struct PacketLogEntry {
  double time_s = 0;
  bool sent = false;
  protocol::Packet packet;
  std::string text;          // decoded
  bool problem = false;      // garbage, an unknown type or an out-of-range value
  size_t garbage_bytes = 0;  // problem entries for skipped bytes: how many
};

class Controller {
 public:
  // now_s: the host's clock when the link is first used (the lease is sent then).
  Controller(std::unique_ptr<Transport> link, const SafetyLimits& limits, double now_s = 0);
  ~Controller();  // the laser goes off before the link closes

  // After a reconnect: the new link starts safe (laser off, no stale servo command).
  void Attach(std::unique_ptr<Transport> link, double now_s);
  void Detach();  // closes the link (the controller turns its laser off when the host goes)

  void SetPan(int degrees);  // clamped; sent at the next allowed Tick
  void SetTilt(int degrees);
  // A laser-on is refused (last_error() says why) while the emergency stop is latched and
  // until the controller has confirmed the lease the host set: a controller that holds
  // another lease (a forged or corrupted lease packet, a reset) would keep the laser on
  // longer than the host believes if the host hangs.
  void SetLaser(bool on, double now_s);
  // Laser off and servos held where they are, and latched: until ResetStop() the laser cannot
  // be switched on and the servos do not move (a refused command says so in last_error()).
  void EmergencyStop(double now_s);
  void ResetStop() { stopped_ = false; }
  bool stopped() const { return stopped_; }
  // Sends what is due, enforces the laser's on-time, reads and parses reports.
  void Tick(double now_s, int read_timeout_ms = 0);

  const ControllerState& state() const { return state_; }
  bool laser_commanded() const { return laser_on_; }
  // The controller replied with exactly the lease the host set (since this link was attached).
  bool lease_confirmed() const { return lease_confirmed_; }
  int lease_ms() const { return int(std::lround(limits_.laser_lease_s * 1000)); }
  // The last "Laser 1" written (each renews the controller's lease).
  double last_renewal_s() const { return laser_renewed_s_; }
  double laser_remaining_s(double now_s) const;
  const std::deque<PacketLogEntry>& log() const { return log_; }
  uint64_t log_serial() const { return log_serial_; }  // entries ever logged (for consumers)
  std::optional<int> pending_pan() const { return pending_pan_; }
  std::optional<int> pending_tilt() const { return pending_tilt_; }
  const SafetyLimits& limits() const { return limits_; }
  // The last packet actually written, for "bytes sent" displays.
  std::optional<protocol::Packet> last_sent(protocol::PacketType type) const;
  bool link_ok() const { return link_ && link_->IsOpen() && !failed_; }
  std::string last_error() const { return error_; }
  // A laser-on report this long after the host commanded off is not the off still on its way.
  static constexpr double kReportGraceS = 0.1;

 private:
  void Send(const protocol::Packet& p, double now_s);
  void Log(double now_s, bool sent, const protocol::Packet& p);
  std::unique_ptr<Transport> link_;
  SafetyLimits limits_;
  protocol::StreamParser parser_;
  ControllerState state_;
  std::optional<int> pending_pan_, pending_tilt_;
  double last_servo_s_ = -1e9;
  bool laser_on_ = false;
  double laser_since_s_ = 0;
  double laser_renewed_s_ = -1e9;   // the last "Laser 1" written (renews the lease)
  double laser_off_sent_s_ = -1e9;  // the last time the host commanded off
  bool stray_on_ = false;           // an uncommanded laser-on is being switched off
  bool lease_confirmed_ = false;
  bool failed_ = false;
  bool stopped_ = false;  // emergency stop latched
  std::string error_;
  std::deque<PacketLogEntry> log_;
  uint64_t log_serial_ = 0;
  size_t garbage_before_ = 0, bad_before_ = 0, packets_before_ = 0;  // of earlier links
  std::array<std::optional<protocol::Packet>, 256> last_sent_;
  double now_s_ = 0;
};

}  // namespace lintel::devices
