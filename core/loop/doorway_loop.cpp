#include "core/loop/doorway_loop.h"

#include <algorithm>
#include <cmath>

#include "core/laser/align.h"
#include "core/pipeline.h"
#include "core/result_json.h"

namespace lintel::loop {

namespace {
constexpr int kPanCentre = 180;  // protocol degrees straight ahead
std::string Fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

const char* StateName(LoopState s) {
  switch (s) {
    case LoopState::kSearch: return "search";
    case LoopState::kVerify: return "verify";
    case LoopState::kSafe: return "safe";
  }
  return "?";
}

std::string Announcement::Text() const {
  const char* side = bearing_deg > 5 ? "on the left" : bearing_deg < -5 ? "on the right" : "ahead";
  return std::string("doorway ") + side + " (" + devices::DirectionName(direction) + "), " +
         Fixed(distance_m, 1) + " m, " + Fixed(width_m, 2) + " m wide";
}

nlohmann::json LoopEvent::ToJson() const {
  nlohmann::json j = {{"t", time_s}, {"event", kind}};
  for (const auto& [k, v] : data.items()) j[k] = v;
  return j;
}

DoorwayLoop::DoorwayLoop(const DetectorParams& params, const LaserModel& model)
    : params_(params), model_(model) {}

double DoorwayLoop::Duty(double now_s) const {
  const double from = now_s - params_.loop.duty_window_s;
  double on = 0;
  for (const auto& [a, b] : laser_spans_) on += std::max(0.0, std::min(b, now_s) - std::max(a, from));
  if (laser_commanded_) on += now_s - std::max(laser_spans_.empty() ? now_s : laser_spans_.back().first, from);
  return on / params_.loop.duty_window_s;
}

void DoorwayLoop::Enter(LoopState s, double now_s, const std::string& why, StepOutput* out) {
  if (s == state_) return;
  out->events.push_back({now_s, "state", {{"from", StateName(state_)}, {"to", StateName(s)}, {"why", why}}});
  state_ = s;
}

void DoorwayLoop::SetLaser(bool on, double now_s, StepOutput* out) {
  if (on == laser_commanded_) {
    if (!on) out->commands.push_back({Command::Kind::kLaser, false, {}});  // off again: harmless, safe
    return;
  }
  laser_commanded_ = on;
  if (on) {
    laser_spans_.push_back({now_s, now_s});
  } else {
    if (!laser_spans_.empty()) laser_spans_.back().second = now_s;
    laser_off_s_ = now_s;
  }
  while (!laser_spans_.empty() && laser_spans_.front().second < now_s - params_.loop.duty_window_s && !(laser_commanded_ && laser_spans_.size() == 1))
    laser_spans_.pop_front();
  out->commands.push_back({Command::Kind::kLaser, on, {}});
}

void DoorwayLoop::Fault(const std::string& what, double now_s, StepOutput* out) {
  if (state_ == LoopState::kVerify)
    out->events.push_back({now_s, "verify", {{"track", verify_track_}, {"verified", false}, {"reason", "abandoned: " + what}}});
  if (state_ != LoopState::kSafe) out->events.push_back({now_s, "fault", {{"what", what}}});
  SetLaser(false, now_s, out);
  Enter(LoopState::kSafe, now_s, what, out);
}

std::optional<std::string> DoorwayLoop::DeviceProblem(const StepInput& in) const {
  const LoopParams& p = params_.loop;
  if ((in.now_s - last_frame_s_) * 1000 > p.camera_timeout_ms)
    return "camera stalled: no frame for " + Fixed((in.now_s - last_frame_s_) * 1000, 0) + " ms";
  if (!in.devices.controller_ok) return "controller link lost";
  if ((in.now_s - in.devices.last_report_s) * 1000 > p.controller_timeout_ms)
    return "controller stalled: no report for " + Fixed((in.now_s - in.devices.last_report_s) * 1000, 0) + " ms";
  return std::nullopt;
}

StepOutput DoorwayLoop::Step(const StepInput& in) {
  StepOutput out;
  if (started_s_ < 0) started_s_ = last_frame_s_ = in.now_s;
  if (in.frame) last_frame_s_ = in.frame->time_s;

  // The watchdogs first: whatever state the loop is in, a device problem makes it safe.
  if (auto problem = DeviceProblem(in)) {
    Fault(*problem, in.now_s, &out);
    return out;
  }
  if (state_ == LoopState::kSafe) Enter(LoopState::kSearch, in.now_s, "devices back", &out);

  if (state_ == LoopState::kVerify) {
    if (in.devices.laser_on == std::optional<bool>(true) && !laser_seen_on_s_) laser_seen_on_s_ = in.now_s;
    if ((in.now_s - verify_start_s_) * 1000 > params_.loop.verify_timeout_ms) {
      const std::string why = laser_seen_on_s_ ? "no laser-on frame in time" : "the controller did not report the laser on";
      out.events.push_back({in.now_s, "verify", {{"track", verify_track_}, {"verified", false}, {"reason", "timed out: " + why}}});
      SetLaser(false, in.now_s, &out);
      // A device that did not answer says nothing about the candidate: no failure counted.
      if (Track* t = tracker_.Find(verify_track_)) t->last_try_s = in.now_s;
      Enter(LoopState::kSearch, in.now_s, "verification timed out", &out);
      return out;
    }
  }
  if (!in.frame) return out;
  // A frame taken while the laser may be on is a verification frame, never a search frame.
  const bool laser_frame = laser_commanded_ || in.devices.laser_on == std::optional<bool>(true) ||
                           (in.frame->time_s - laser_off_s_) * 1000 < params_.loop.settle_ms;
  if (laser_frame)
    OnLaserFrame(in, &out);
  else
    OnCleanFrame(in, &out);
  return out;
}

void DoorwayLoop::OnCleanFrame(const StepInput& in, StepOutput* out) {
  const CameraFrame& f = *in.frame;
  last_off_ = f;
  const FrameResult result = DetectDoorways(f.image, params_);
  std::vector<float> scores;
  for (const DoorCandidate& d : result.doors) scores.push_back(d.score);
  tracker_.Update(DoorBoxesInSource(result, {}), f.time_s, params_.loop, scores);
  while (!failed_.empty() && f.time_s - failed_.front().time_s > 4 * params_.loop.reverify_s) failed_.pop_front();
  for (Track& t : tracker_.mutable_tracks()) {
    if (t.hits != 1) continue;  // a new track
    for (const Failed& x : failed_)
      if (IoU(t.box, x.box) > 0.5) {
        t.failures = std::max(t.failures, x.failures);
        t.last_try_s = std::max(t.last_try_s, x.time_s);
      }
  }
  memory_.Forget(f.time_s, params_.loop);
  if (state_ != LoopState::kSearch) return;

  // The candidate most worth a verification: persistent, seen now, not tried lately. Never
  // tried comes first, then verified ones (their distance class may change), then ones that
  // failed, each failure doubling its wait: the laser's duty cycle goes to real doorways.
  const LoopParams& p = params_.loop;
  const Track* pick = nullptr;
  auto rank = [](const Track& t) { return t.last_try_s < -1e8 ? 0 : t.verified ? 1 : 2; };
  for (const Track& t : tracker_.tracks()) {
    const double wait = p.reverify_s * double(1 << std::min(t.failures, 5));
    if (t.hits < p.persist_frames || t.missed > 0 || f.time_s - t.last_try_s < wait) continue;
    if (!pick || rank(t) < rank(*pick) ||
        (rank(t) == rank(*pick) && (t.last_try_s < pick->last_try_s || (t.last_try_s == pick->last_try_s && t.hits > pick->hits))))
      pick = &t;
  }
  if (!pick) return;
  const double budget = p.laser_duty_max - p.verify_timeout_ms / 1000 / p.duty_window_s;
  if (Duty(f.time_s) > budget) {
    if (!duty_blocked_) out->events.push_back({f.time_s, "skip", {{"why", "laser duty cycle at its limit"}, {"duty", Duty(f.time_s)}}});
    duty_blocked_ = true;
    return;
  }
  duty_blocked_ = false;
  verify_track_ = pick->id;
  verify_box_ = pick->box;
  verify_start_s_ = f.time_s;
  laser_seen_on_s_.reset();
  Enter(LoopState::kVerify, f.time_s, "track " + std::to_string(pick->id) + " persisted " + std::to_string(pick->hits) + " frames", out);
  out->events.back().data["trigger_frame"] = f.index;
  // The candidate's confidence: its smoothed score and how long it has been tracked.
  out->events.back().data["score"] = std::round(pick->score * 100) / 100;
  out->events.back().data["persistence"] = std::round(Persistence(*pick, p) * 100) / 100;
  out->events.back().data["confidence"] = std::round(Confidence(*pick, p) * 100) / 100;
  SetLaser(true, f.time_s, out);
}

void DoorwayLoop::OnLaserFrame(const StepInput& in, StepOutput* out) {
  if (state_ != LoopState::kVerify || !laser_seen_on_s_) return;
  // The exposure must start after the laser came on, plus its settle time.
  if ((in.frame->time_s - *laser_seen_on_s_) * 1000 < params_.loop.settle_ms) return;
  SetLaser(false, in.now_s, out);  // as soon as the pair is in hand: the laser's on-time is short
  Verify(*in.frame, in, out);
  Enter(LoopState::kSearch, in.now_s, "verification done", out);
}

void DoorwayLoop::Verify(const CameraFrame& on, const StepInput& in, StepOutput* out) {
  Track* track = tracker_.Find(verify_track_);
  if (track) track->last_try_s = in.now_s;
  if (!last_off_) return;
  const CameraFrame& off = *last_off_;
  const cv::Rect2f box = track ? track->box : verify_box_;
  // The pair as taken and, if enabled, with the off frame warped onto the on frame (the
  // chair moved between them). Each is a measurement of the same scene; the candidate is a
  // doorway if either shows one. (A trap fails on geometry, flush or proud or without a
  // wall, which neither measurement can fake; tests/loop checks that none is announced.)
  last_laser_ = AnalyseLaser(on.image, off.image, model_, params_);
  Verification v = VerifyOpening(last_laser_->range, last_laser_->walls, box.x, box.x + box.width,
                                 params_.verify, model_);
  bool aligned = false;
  if (!v.verified && params_.loop.align_pair) {
    bool ok = false;
    const cv::Mat warped = AlignPair(on.image, off.image, &ok);
    if (ok) {
      LaserFrame l = AnalyseLaser(on.image, warped, model_, params_);
      Verification w = VerifyOpening(l.range, l.walls, box.x, box.x + box.width, params_.verify, model_);
      if (w.verified) {
        last_laser_ = std::move(l);
        v = w;
        aligned = true;
      }
    }
  }
  last_verification_ = v;
  // Bearing from the camera's axis, turned by the pan unit to the chair's frame.
  const double bearing = v.bearing_deg + (in.devices.pan - kPanCentre);
  out->events.push_back({in.now_s, "verify",
                         {{"track", verify_track_}, {"verified", v.verified}, {"reason", v.reason},
                          {"box", {box.x, box.y, box.width, box.height}}, {"on_frame", on.index},
                          {"off_frame", off.index}, {"aligned", aligned}, {"distance_m", v.distance_m},
                          {"bearing_deg", bearing}, {"width_m", v.width_m}}});
  if (!v.verified) {  // never announced
    if (track) ++track->failures;
    failed_.push_back({box, in.now_s, track ? track->failures : 1});
    return;
  }
  if (track) {
    track->verified = true;
    track->failures = 0;
  }
  const LoopParams& p = params_.loop;
  Doorway& d = memory_.Observe(v.distance_m, bearing, in.now_s, p);
  if (track) track->doorway = d.id;
  if (v.distance_m > p.announce_max_m) {
    out->events.push_back({in.now_s, "skip", {{"why", "verified but beyond loop.announce_max_m"}, {"doorway", d.id}}});
    return;
  }
  const devices::Direction dir = devices::DirectionOfBearing(bearing);
  const std::string cls = DistanceClass(v.distance_m, p);
  if (d.announced_direction == dir && d.announced_class == cls) return;  // said already
  if (!in.devices.glove_ok) {
    out->events.push_back({in.now_s, "skip", {{"why", "glove not connected: doorway not announced"}, {"doorway", d.id}}});
    return;
  }
  Announcement a;
  a.doorway = d.id;
  a.time_s = in.now_s;
  a.distance_m = v.distance_m;
  a.bearing_deg = bearing;
  a.width_m = v.width_m;
  a.direction = dir;
  a.distance_class = cls;
  // Latency runs from the frame the candidate was last seen in before the laser came on.
  a.trigger_frame = off.index;
  a.trigger_time_s = off.time_s;
  d.announced_direction = dir;
  d.announced_class = cls;
  ++d.announcements;
  out->commands.push_back({Command::Kind::kGlove, false, devices::DoorwayAnnouncement(dir, v.distance_m)});
  out->events.push_back({in.now_s, "announce",
                         {{"doorway", d.id}, {"text", a.Text()}, {"direction", devices::DirectionName(dir)},
                          {"distance_class", cls}, {"distance_m", a.distance_m}, {"bearing_deg", bearing},
                          {"width_m", a.width_m}, {"repeat", d.announcements > 1},
                          {"trigger_frame", a.trigger_frame}}});
  out->announcement = a;
}

}  // namespace lintel::loop
