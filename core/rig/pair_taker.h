// Laser-off / laser-on exposure pairs taken the way the loop takes them, for the bench and for
// calibration: a clean laser-off frame (the laser reported off, and the exposure started
// settle_ms after it was last on), then laser on; the first frame whose exposure starts
// settle_ms after the controller reported the laser on is the laser-on frame; laser off at
// once. The laser is never on outside a pair, a pair waits while the duty cycle is at its
// limit, and a controller that does not confirm the laser ends the request with a message.
// A pure state machine: frames, the devices' view and the time go in, laser commands come out.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>

#include "core/devices/controller.h"
#include "core/loop/doorway_loop.h"
#include "core/params/params.h"

namespace lintel::loop {

struct PairTakerOptions {
  double settle_ms = 10;               // loop.settle_ms
  double confirm_timeout_ms = 400;     // the controller must report the laser on within this
  double frame_timeout_ms = 600;       // loop.verify_timeout_ms: laser on to the laser-on frame
  double controller_timeout_ms = 500;  // loop.controller_timeout_ms: reports must keep coming
  double duty_max = 0.2, duty_window_s = 10;  // loop.laser_duty_max over loop.duty_window_s
  static PairTakerOptions FromLoop(const LoopParams& p);
};

// The devices as a PairTaker sees them, read from the controller each step: the laser as last
// reported on a live link, and when a report last arrived (a silent controller shows).
class ControllerView {
 public:
  ControllerView(const devices::Controller& c, double now_s)
      : packets_(c.state().packets), last_report_s_(now_s) {}
  DeviceView Update(const devices::Controller& c, double now_s);

 private:
  size_t packets_;
  double last_report_s_;
};

struct LaserPair {
  CameraFrame off, on;
  double laser_on_ms = 0;  // from the command on to the command off
  int serial = 0;          // pairs taken so far by this taker, from 1
};

struct PairTick {
  std::optional<bool> laser;      // a command for the controller
  std::optional<LaserPair> pair;  // a pair completed in this step
  std::string failure;            // the request ended without its pairs: why
};

class PairTaker {
 public:
  explicit PairTaker(const PairTakerOptions& options) : options_(options) {}

  // New limits for the next request; the laser's history (the duty cycle) is kept.
  void SetOptions(const PairTakerOptions& options) { options_ = options; }
  // Takes `pairs` pairs (0: one after another until Stop).
  void Request(int pairs);
  // Ends the request; the laser goes off if it was on.
  PairTick Stop(double now_s);
  PairTick Step(double now_s, const std::optional<CameraFrame>& frame, const DeviceView& devices);

  bool busy() const { return phase_ != Phase::kIdle; }
  bool laser_commanded() const { return laser_; }
  bool duty_waiting() const { return duty_waiting_; }  // a pair waits for the duty cycle
  int pairs_taken() const { return serial_; }
  double Duty(double now_s) const;  // commanded on-time share over the window

 private:
  enum class Phase { kIdle, kWantOff, kWantOn };
  void Laser(bool on, double now_s, PairTick* out);
  void Fail(const std::string& why, double now_s, PairTick* out);

  PairTakerOptions options_;
  Phase phase_ = Phase::kIdle;
  int wanted_ = 0;  // pairs still to take (-1: until Stop)
  bool laser_ = false;
  double on_command_s_ = 0, off_command_s_ = -1e9, reported_on_s_ = -1e9;
  std::optional<double> confirmed_s_;  // the controller reported on (this pair)
  std::optional<CameraFrame> off_;
  std::deque<std::pair<double, double>> spans_;  // commanded on..off
  bool duty_waiting_ = false;
  int serial_ = 0;
};

}  // namespace lintel::loop
