#include "core/rig/pair_taker.h"

#include <algorithm>
#include <cmath>

namespace lintel::loop {

PairTakerOptions PairTakerOptions::FromLoop(const LoopParams& p) {
  PairTakerOptions o;
  o.settle_ms = p.settle_ms;
  o.frame_timeout_ms = p.verify_timeout_ms;
  // The confirmation may take as long as the pair may hold the laser on (the bound the duty
  // cycle and the lease are sized for); a longer loop.verify_timeout_ms gives a slow or loaded
  // controller link that much longer to answer.
  o.confirm_timeout_ms = std::max(o.confirm_timeout_ms, p.verify_timeout_ms);
  o.controller_timeout_ms = p.controller_timeout_ms;
  o.duty_max = p.laser_duty_max;
  o.duty_window_s = p.duty_window_s;
  return o;
}

DeviceView ControllerView::Update(const devices::Controller& c, double now_s) {
  if (c.state().packets != packets_) {
    packets_ = c.state().packets;
    last_report_s_ = now_s;
  }
  DeviceView view;
  view.controller_ok = c.link_ok();
  view.laser_on = c.link_ok() ? c.state().laser : std::nullopt;
  view.last_report_s = last_report_s_;
  return view;
}

void PairTaker::Request(int pairs) {
  wanted_ = pairs > 0 ? pairs : -1;
  if (phase_ == Phase::kIdle) phase_ = Phase::kWantOff;
}

double PairTaker::Duty(double now_s) const {
  const double from = now_s - options_.duty_window_s;
  double on = 0;
  for (const auto& [a, b] : spans_) on += std::max(0.0, std::min(b, now_s) - std::max(a, from));
  if (laser_) on += now_s - std::max(on_command_s_, from);
  return on / options_.duty_window_s;
}

void PairTaker::Laser(bool on, double now_s, PairTick* out) {
  out->laser = on;  // an off is sent again even when already off: harmless, and safe
  if (on == laser_) return;
  laser_ = on;
  if (on) {
    on_command_s_ = now_s;
  } else {
    spans_.push_back({on_command_s_, now_s});
    off_command_s_ = now_s;
  }
  while (!spans_.empty() && spans_.front().second < now_s - options_.duty_window_s)
    spans_.pop_front();
}

void PairTaker::Fail(const std::string& why, double now_s, PairTick* out) {
  Laser(false, now_s, out);
  out->failure = why;
  phase_ = Phase::kIdle;
  wanted_ = 0;
  off_.reset();
}

PairTick PairTaker::Stop(double now_s) {
  PairTick out;
  Laser(false, now_s, &out);
  phase_ = Phase::kIdle;
  wanted_ = 0;
  off_.reset();
  duty_waiting_ = false;
  return out;
}

PairTick PairTaker::Step(double now_s, const std::optional<CameraFrame>& frame,
                         const DeviceView& devices) {
  PairTick out;
  if (devices.laser_on == std::optional<bool>(true)) reported_on_s_ = now_s;
  if (phase_ == Phase::kIdle) {
    if (laser_) Laser(false, now_s, &out);
    return out;
  }
  const auto ms = [](double s) { return std::to_string(int(std::lround(s * 1000))); };
  if (!devices.controller_ok) {
    Fail("the controller link is down: laser off, no pair", now_s, &out);
    return out;
  }
  if ((now_s - devices.last_report_s) * 1000 > options_.controller_timeout_ms) {
    Fail("the controller stopped reporting (" + ms(now_s - devices.last_report_s) +
             " ms): laser off, no pair",
         now_s, &out);
    return out;
  }
  const double settle_s = options_.settle_ms / 1000;
  if (phase_ == Phase::kWantOff) {
    if (!frame) return out;
    // A clean laser-off exposure: reported off, and started settle_ms after the laser was last
    // known on or commanded off (its light may reach an exposure that started before).
    const bool clean = devices.laser_on == std::optional<bool>(false) &&
                       frame->time_s - off_command_s_ >= settle_s &&
                       frame->time_s - reported_on_s_ >= settle_s;
    if (!clean) return out;
    // Room in the duty cycle for a whole pair at its longest.
    duty_waiting_ =
        Duty(now_s) + options_.frame_timeout_ms / 1000 / options_.duty_window_s > options_.duty_max;
    if (duty_waiting_) return out;
    off_ = frame;
    confirmed_s_.reset();
    phase_ = Phase::kWantOn;
    Laser(true, now_s, &out);
    return out;
  }
  // kWantOn
  if (devices.laser_on == std::optional<bool>(true) && !confirmed_s_) confirmed_s_ = now_s;
  // (The pair's laser is on at most frame_timeout_ms, so the report must come by then too.)
  const double confirm_ms = std::min(options_.confirm_timeout_ms, options_.frame_timeout_ms);
  if (!confirmed_s_ && (now_s - on_command_s_) * 1000 > confirm_ms) {
    Fail("the controller did not confirm the laser on within " + ms(confirm_ms / 1000) +
             " ms: laser off, no pair (is the laser driver powered?)",
         now_s, &out);
    return out;
  }
  if (confirmed_s_ && frame && frame->time_s - *confirmed_s_ >= settle_s) {
    LaserPair pair;
    pair.off = *off_;
    pair.on = *frame;
    pair.laser_on_ms = (now_s - on_command_s_) * 1000;
    Laser(false, now_s, &out);  // as soon as the pair is in hand
    pair.serial = ++serial_;
    out.pair = std::move(pair);
    off_.reset();
    if (wanted_ > 0) --wanted_;
    phase_ = wanted_ == 0 ? Phase::kIdle : Phase::kWantOff;
    return out;
  }
  if ((now_s - on_command_s_) * 1000 > options_.frame_timeout_ms)
    Fail("no laser-on frame within " + ms(options_.frame_timeout_ms / 1000) +
             " ms of the laser on: is the camera running?",
         now_s, &out);
  return out;
}

}  // namespace lintel::loop
