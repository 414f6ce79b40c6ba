#include "core/loop/loop_host.h"

#include <algorithm>

namespace lintel::loop {

LoopHost::LoopHost(const DetectorParams& params, const LaserModel& model,
                   const devices::SafetyLimits& limits, double start_s,
                   std::function<double()> clock, Reopen controller, Reopen glove)
    : machine_(params, model),
      laser_(start_s, limits.laser_lease_s, params.loop.duty_window_s),
      clock_(std::move(clock)),
      chair_speed_(params.loop.chair_speed),
      reopen_controller_(std::move(controller)),
      reopen_glove_(std::move(glove)),
      last_report_s_(start_s),
      last_reconnect_s_(start_s) {}

HostTick LoopHost::Tick(double now_s, std::optional<CameraFrame> frame,
                        devices::Controller& controller, devices::Glove& glove) {
  HostTick t;
  controller.Tick(now_s, 0);
  glove.Tick(now_s, 0);
  // A link that went away is opened again as soon as its device is back.
  if (now_s - last_reconnect_s_ >= kReconnectS) {
    last_reconnect_s_ = now_s;
    if (!controller.link_ok() && reopen_controller_)
      if (auto link = reopen_controller_()) {
        controller.Attach(std::move(link), now_s);
        t.reconnected.push_back("controller");
      }
    if (!glove.link_ok() && reopen_glove_)
      if (auto link = reopen_glove_()) {
        glove.Attach(std::move(link), now_s);
        t.reconnected.push_back("glove");
      }
  }
  const devices::ControllerState& cs = controller.state();
  if (cs.packets != last_packets_) {
    last_packets_ = cs.packets;
    last_report_s_ = now_s;
  }
  // The laser as reported (the controller's word, not our command), bounded by the lease.
  laser_.Observe(now_s, LaserAccount::EvidenceOf(controller));

  t.input.now_s = now_s;
  t.input.devices.controller_ok = controller.link_ok();
  t.input.devices.glove_ok = glove.link_ok();
  t.input.devices.laser_on = controller.link_ok() ? cs.laser : std::nullopt;
  t.input.devices.last_report_s = last_report_s_;
  t.input.devices.pan = cs.pan.value_or(180);
  t.input.devices.uncommanded_laser = cs.uncommanded_laser;
  if (frame) {
    t.input.frame = std::move(frame);
    tally_.OnFrame();
  }
  t.output = machine_.Step(t.input);
  // The controller first (the laser and the pan unit), then the glove: a doorway's news never
  // holds up a laser-off.
  for (const Command& c : t.output.commands) {
    if (const auto* laser = std::get_if<LaserCommand>(&c)) controller.SetLaser(laser->on, clock_());
    if (const auto* pan = std::get_if<PanCommand>(&c)) controller.SetPan(pan->pan);
  }
  for (const LoopEvent& e : t.output.events) tally_.OnEvent(e);
  bool glove_cmd = false;
  for (const Command& c : t.output.commands) {
    const auto* g = std::get_if<GloveCommand>(&c);
    if (!g) continue;
    glove_cmd = true;
    std::string why;
    const bool sent = glove.Play(g->pattern, clock_(), &why);
    const double at = clock_();
    if (!sent) {
      t.glove_errors.push_back(why);
      continue;
    }
    const Announcement& a = g->announcement;
    GloveNews news{a, at, 1000 * (at - a.trigger_time_s - a.waited_s)};
    tally_.OnAnnounced(a, news.latency_ms);
    t.told.push_back(news);
  }
  if (t.output.announcement && !glove_cmd && speaker_) {  // speech alone tells it
    const Announcement& a = *t.output.announcement;
    GloveNews news{a, now_s, 1000 * (now_s - a.trigger_time_s - a.waited_s), false};
    tally_.OnAnnounced(a, news.latency_ms);
    t.told.push_back(news);
  }
  if (speaker_) {
    Speak(t, now_s, controller);
    t.spoken = speaker_->TakeReports();
  }
  return t;
}

void LoopHost::Speak(const HostTick& t, double now_s, const devices::Controller& controller) {
  using speech::SafetyMessage;
  auto safety = [&](SafetyMessage m) {
    speech::Utterance u;
    u.priority = speech::Priority::kSafety;
    u.safety = m;
    u.decided_s = now_s;
    speaker_->Offer(u, now_s);
  };
  for (const LoopEvent& e : t.output.events) {
    if (const auto* f = e.As<FaultEvent>()) {
      switch (f->kind) {
        case FaultKind::kLaserUncommanded:
          safety(SafetyMessage::kLaserFault);
          break;
        case FaultKind::kCameraStalled:
          safety(SafetyMessage::kCameraStalled);
          break;
        case FaultKind::kControllerLost:
        case FaultKind::kControllerStalled:
          safety(SafetyMessage::kControllerLost);
          break;
      }
    }
    if (const auto* w = e.As<WithdrawEvent>()) speaker_->Withdraw(w->doorway, now_s);
  }
  if (controller.stopped() && !stop_latched_) safety(SafetyMessage::kEmergencyStop);
  stop_latched_ = controller.stopped();
  if (t.output.announcement) {
    const Announcement& a = *t.output.announcement;
    speech::Utterance u;
    u.priority = speech::Priority::kDoorway;
    u.decided_s = now_s;
    u.doorway = a.doorway;
    u.news = {a.distance_m, a.bearing_deg, a.width_m};
    u.chair_speed = chair_speed_;
    speaker_->Offer(u, now_s);
  }
  speaker_->Tick(now_s);
}

bool LoopHost::SwitchOffAndConfirm(devices::Controller& controller, double wait_s,
                                   const std::function<double()>& tick) {
  // The controller's laser switches some ms after the command; a link that is down cannot
  // confirm anything.
  controller.SetLaser(false, clock_());
  for (const double until = clock_() + wait_s; clock_() < until;) {
    const double now = tick();
    controller.Tick(now, 10);
    laser_.Observe(now, LaserAccount::EvidenceOf(controller));
    if (laser_.known_off()) break;
  }
  laser_.Finish(clock_());
  return laser_.known_off();
}

}  // namespace lintel::loop
