#include "core/loop/doorway_loop.h"

#include <algorithm>
#include <cmath>

#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/detect/vanishing_point.h"
#include "core/devices/controller.h"
#include "core/loop/duty_window.h"
#include "core/loop/pair_measure.h"
#include "core/loop/pan_geometry.h"
#include "core/loop/retry_policy.h"
#include "core/util/angles.h"

namespace lintel::loop {

namespace {
std::string Fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

std::string Announcement::Text() const {
  const char* side = bearing_deg > 5 ? "on the left" : bearing_deg < -5 ? "on the right" : "ahead";
  return std::string("doorway ") + side + " (" + devices::DirectionName(direction) + "), " +
         Fixed(distance_m, 1) + " m, " + Fixed(width_m, 2) + " m wide";
}

DoorwayLoop::DoorwayLoop(const DetectorParams& params, const LaserModel& model)
    : params_(params), model_(model) {}

bool DoorwayLoop::Notifiable(const StepInput& in) const {
  return (params_.notify.glove && in.devices.glove_ok) || params_.notify.speech;
}

double DoorwayLoop::Duty(double now_s) const {
  const double from = now_s - params_.loop.duty_window_s;
  double on = OnTimeIn(laser_spans_, from, now_s) + OnTimeIn(stray_spans_, from, now_s);
  if (laser_commanded_)
    on += now_s - std::max(laser_spans_.empty() ? now_s : laser_spans_.back().first, from);
  return on / params_.loop.duty_window_s;
}

StateEvent* DoorwayLoop::Enter(LoopState s, double now_s, StateWhy why, const std::string& text,
                               StepOutput* out) {
  if (s == state_) return nullptr;
  StateEvent e;
  e.from = state_;
  e.to = s;
  e.why = why;
  e.text = text;
  out->events.push_back({now_s, e});
  state_ = s;
  return &std::get<StateEvent>(out->events.back().data);
}

void DoorwayLoop::SetLaser(bool on, double now_s, StepOutput* out) {
  if (on == laser_commanded_) {
    if (!on) out->commands.push_back(LaserCommand{false});  // off again: harmless, safe
    return;
  }
  laser_commanded_ = on;
  if (on) {
    laser_spans_.push_back({now_s, now_s});
  } else {
    if (!laser_spans_.empty()) laser_spans_.back().second = now_s;
    laser_off_s_ = now_s;
  }
  while (!laser_spans_.empty() &&
         laser_spans_.front().second < now_s - params_.loop.duty_window_s &&
         !(laser_commanded_ && laser_spans_.size() == 1))
    laser_spans_.pop_front();
  out->commands.push_back(LaserCommand{on});
}

void DoorwayLoop::Fault(const FaultEvent& fault, double now_s, StepOutput* out) {
  if (hand_) {
    VerifyEvent v;
    v.track = hand_->track;
    v.end = VerifyEnd::kAbandoned;
    v.reason = "abandoned: " + fault.what;
    out->events.push_back({now_s, v});
    hand_.reset();
  }
  // Off, and said once more when the loop goes safe (a controller that missed it hears it
  // again), not on every step while it stays safe.
  if (state_ != LoopState::kSafe || laser_commanded_) SetLaser(false, now_s, out);
  // Each fault once, however many steps it lasts; another kind while safe is said too.
  if (state_ != LoopState::kSafe || fault.kind != safe_kind_) out->events.push_back({now_s, fault});
  safe_kind_ = fault.kind;
  Enter(LoopState::kSafe, now_s, StateWhy::kFault, fault.what, out);
}

std::optional<FaultEvent> DoorwayLoop::DeviceProblem(const StepInput& in, bool stray) const {
  const LoopParams& p = params_.loop;
  if ((in.now_s - last_frame_s_) * 1000 > p.camera_timeout_ms)
    return FaultEvent{
        FaultKind::kCameraStalled,
        "camera stalled: no frame for " + Fixed((in.now_s - last_frame_s_) * 1000, 0) + " ms"};
  if (!in.devices.controller_ok)
    return FaultEvent{FaultKind::kControllerLost, "controller link lost"};
  if ((in.now_s - in.devices.last_report_s) * 1000 > p.controller_timeout_ms)
    return FaultEvent{FaultKind::kControllerStalled,
                      "controller stalled: no report for " +
                          Fixed((in.now_s - in.devices.last_report_s) * 1000, 0) + " ms"};
  // Light the loop did not ask for (a forged or corrupted packet, a stray report), caught by
  // the controller's link or seen here: whatever is in hand ends, and nothing is searched or
  // measured until the controller reports it off. The grace covers an "on" report sent before
  // the loop's "off" arrived.
  if (stray || (in.devices.laser_on == std::optional<bool>(true) && !laser_commanded_ &&
                in.now_s - laser_off_s_ > devices::Controller::kReportGraceS))
    return FaultEvent{FaultKind::kLaserUncommanded,
                      "laser reported on without a command (a forged or corrupted packet?)"};
  return std::nullopt;
}

StepOutput DoorwayLoop::Step(const StepInput& in) {
  StepOutput out;
  if (started_s_ < 0) started_s_ = last_frame_s_ = in.now_s;
  if (in.frame) last_frame_s_ = in.frame->time_s;
  // A laser reported on that the loop did not command (a forged or corrupted packet, or the
  // off still on its way) is light all the same: it counts against the duty cycle.
  if (in.devices.laser_on == std::optional<bool>(true) && !laser_commanded_ && last_step_s_ >= 0) {
    if (!stray_spans_.empty() && stray_spans_.back().second == last_step_s_)
      stray_spans_.back().second = in.now_s;
    else
      stray_spans_.push_back({last_step_s_, in.now_s});
  }
  while (!stray_spans_.empty() &&
         stray_spans_.front().second < in.now_s - params_.loop.duty_window_s)
    stray_spans_.pop_front();
  last_step_s_ = in.now_s;

  // The watchdogs first: whatever state the loop is in, a device problem makes it safe.
  const bool stray = in.devices.uncommanded_laser != uncommanded_seen_;
  uncommanded_seen_ = in.devices.uncommanded_laser;
  if (auto problem = DeviceProblem(in, stray)) {
    Fault(*problem, in.now_s, &out);
    return out;
  }
  if (state_ == LoopState::kSafe) {
    Enter(LoopState::kSearch, in.now_s, StateWhy::kDevicesBack, "devices back", &out);
    // Home, sent again: a command given before the fault may have been lost with the link
    // (a reconnected controller starts with no servo command), and a pan that never arrives
    // would leave every frame unsearched.
    pan_target_ = -1;
    PanHome(&out);
  }
  if (in.devices.pan != seen_pan_) {
    seen_pan_ = in.devices.pan;
    pan_changed_s_ = in.now_s;
  }

  if (hand_ && hand_->aiming) {
    if ((in.now_s - hand_->aim_start_s) * 1000 > params_.loop.aim_timeout_ms) {
      TimedOut("the pan unit did not reach " + std::to_string(pan_target_) + " deg",
               StateWhy::kCentringTimedOut, "centring timed out", in.now_s, &out);
      return out;
    }
  } else if (hand_) {
    // Only a report after this pair's own command says its light is on.
    if (in.devices.laser_on == std::optional<bool>(true) && laser_commanded_ &&
        !hand_->laser_seen_on_s)
      hand_->laser_seen_on_s = in.now_s;
    if ((in.now_s - hand_->laser_start_s) * 1000 > params_.loop.verify_timeout_ms) {
      const std::string why = hand_->laser_seen_on_s ? "no laser-on frame in time"
                                                     : "the controller did not report the laser on";
      TimedOut(why, StateWhy::kVerificationTimedOut, "verification timed out", in.now_s, &out);
      return out;
    }
  }
  if (in.devices.laser_on == std::optional<bool>(true)) laser_reported_on_s_ = in.now_s;
  AnnouncePending(in, &out);  // a verified doorway that waited for the glove
  if (!in.frame) return out;
  // A frame taken while the laser may be on is a verification frame, never a search frame.
  // Frame times are the start of the exposure; the laser's light may reach one that started
  // up to settle_ms after it was last known on (or commanded off).
  const double settle_s = params_.loop.settle_ms / 1000;
  const bool laser_frame = laser_commanded_ || in.devices.laser_on == std::optional<bool>(true) ||
                           in.frame->time_s - laser_off_s_ < settle_s ||
                           in.frame->time_s - laser_reported_on_s_ < settle_s;
  if (laser_frame)
    OnLaserFrame(in, &out);
  else if (PanSteady(in))  // a frame taken while the camera turns is blurred and moving: skipped
    OnCleanFrame(in, &out);
  return out;
}

void DoorwayLoop::TimedOut(const std::string& why, StateWhy state_why,
                           const std::string& state_text, double now_s, StepOutput* out) {
  VerifyEvent v;
  v.track = hand_->track;
  v.end = VerifyEnd::kTimedOut;
  v.reason = "timed out: " + why;
  out->events.push_back({now_s, v});
  // A device that did not answer says nothing about the candidate: no failure counted.
  if (Track* t = tracker_.Find(hand_->track)) t->last_try_s = now_s;
  EndVerification(state_why, state_text, now_s, out);
}

void DoorwayLoop::EndVerification(StateWhy why, const std::string& text, double now_s,
                                  StepOutput* out) {
  SetLaser(false, now_s, out);
  hand_.reset();
  Enter(LoopState::kSearch, now_s, why, text, out);
  PanHome(out);
}

bool DoorwayLoop::PanSteady(const StepInput& in) const {
  return std::abs(in.devices.pan - pan_target_) <= 1 &&
         (in.frame->time_s - pan_changed_s_) * 1000 >= params_.loop.pan_settle_ms;
}

void DoorwayLoop::SetPan(int pan, StepOutput* out) {
  if (pan == pan_target_) return;
  pan_target_ = pan;
  out->commands.push_back(PanCommand{pan});
}

void DoorwayLoop::PanHome(StepOutput* out) { SetPan(kPanAhead, out); }

bool DoorwayLoop::NeedsCentring(const cv::Rect2f& box) const {
  return params_.loop.centre_pan && OuterBearing(model_, box) > params_.loop.centre_beyond_deg;
}

void DoorwayLoop::Turned(double turn) {
  for (Track& t : tracker_.mutable_tracks()) {
    t.box = TurnedBox(model_, t.box, turn);
    t.seen = TurnedBox(model_, t.seen, turn);
  }
  for (Failed& f : failed_) {
    f.box = TurnedBox(model_, f.box, turn);
    if (f.vp_u) f.vp_u = TurnedColumn(model_, *f.vp_u, turn);
  }
  if (hand_) hand_->box = TurnedBox(model_, hand_->box, turn);
}

cv::Rect2f DoorwayLoop::FailedBoxNow(const Failed& x) const {
  cv::Rect2f box = x.box;  // shifted by the camera's own turn since (the pan's is in already)
  if (x.vp_u && off_vp_u_) box.x += float(*off_vp_u_ - *x.vp_u);
  return box;
}

bool DoorwayLoop::InCorridor(const Track& t) const {
  for (const Failed& x : failed_)
    if (x.across && t.last_try_s < x.time_s && ColumnsInside(t.seen, FailedBoxNow(x)) > 0.5f)
      return true;  // (a track tried since that refusal keeps its own wait)
  return false;
}

void DoorwayLoop::StartLaser(const CameraFrame& f, StepOutput* out) {
  hand_->aiming = false;
  hand_->laser_start_s = f.time_s;
  hand_->laser_seen_on_s.reset();
  SetLaser(true, f.time_s, out);
}

void DoorwayLoop::OnCleanFrame(const StepInput& in, StepOutput* out) {
  const CameraFrame& f = *in.frame;
  last_off_ = f;
  ++frames_searched_;
  last_search_s_ = f.time_s;
  const FrameResult result = DetectDoorways(f.image, params_);
  std::optional<double> vp_u;
  if (const auto vp = FindVanishingPoint(result.merged_horizontal, result.working.size()))
    vp_u = vp->point.x * result.working_to_frame;
  if (in.devices.pan != tracker_pan_) {
    double turn = in.devices.pan - tracker_pan_;
    // The camera also turns by itself while the pan unit moves (a sway of the camera, a turn
    // of the chair): the vanishing point, seen before and after, says by how much. More than
    // a turn the chair makes in an aim is taken for a wrong vanishing point and left out.
    constexpr double kMaxOwnTurnDeg = 10;
    if (vp_u && off_vp_u_) {
      const double own = ColumnBearing(model_, TurnedColumn(model_, *off_vp_u_, turn)) -
                         ColumnBearing(model_, *vp_u);
      if (std::abs(own) <= kMaxOwnTurnDeg) turn += own;
    }
    Turned(turn);
    tracker_pan_ = in.devices.pan;
  }
  off_vp_u_ = vp_u;
  std::vector<float> scores;
  for (const DoorCandidate& d : result.doors) scores.push_back(d.score);
  off_boxes_ = DoorBoxesInSource(result, {});
  tracker_.Update(off_boxes_, f.time_s, params_.loop, scores);
  while (!failed_.empty() && f.time_s - failed_.front().time_s > 4 * params_.loop.reverify_s)
    failed_.pop_front();
  for (Track& t : tracker_.mutable_tracks()) {
    if (t.hits != 1) continue;  // a new track
    for (const Failed& x : failed_)
      if (!x.across && IoU(t.box, FailedBoxNow(x)) > 0.5) {
        t.failures = std::max(t.failures, x.failures);
        t.last_try_s = std::max(t.last_try_s, x.time_s);
      }
  }
  memory_.Forget(f.time_s, params_.loop);
  if (hand_ && hand_->aiming) {  // centred: this frame is the laser-off frame
    // The turn is known, the chair's own travel during it is not: a near doorway's bearing
    // moves by degrees in an aim, and the tracker may lose it. Then the detection nearest the
    // turned box, over the same rows, is the one measured.
    if (Track* t = tracker_.Find(hand_->track); t && t->missed > 0)
      if (const auto near = NearestOverSameRows(t->box, off_boxes_)) t->seen = *near, t->missed = 0;
    out->events.push_back(
        {f.time_s, AimedEvent{hand_->track, in.devices.pan, f.index,
                              std::round((f.time_s - hand_->aim_start_s) * 1000)}});
    StartLaser(f, out);
    return;
  }
  if (state_ != LoopState::kSearch) return;

  // The candidate most worth a verification: persistent, seen now, not tried lately (the
  // waits are in retry_policy.h), not over a place that spanned the corridor. Never tried
  // comes first, then verified ones (their distance class may change), then ones that
  // failed: the laser's duty cycle goes to real doorways. Once loop.reserve_from of the limit
  // is spent, only candidates tracked loop.reserve_persist_frames are measured: a doorway the
  // chair approaches is seen for many frames, a chance pairing of jambs for a few. A pair
  // holds the laser on at most loop.verify_timeout_ms: one is started only with that much room.
  const LoopParams& p = params_.loop;
  const double budget = p.laser_duty_max - p.verify_timeout_ms / 1000 / p.duty_window_s;
  const double duty = Duty(f.time_s);
  const int persist = duty > p.reserve_from * p.laser_duty_max
                          ? std::max(p.persist_frames, p.reserve_persist_frames)
                          : p.persist_frames;
  const Track* pick = nullptr;
  auto rank = [](const Track& t) { return t.last_try_s < -1e8 ? 0 : t.verified ? 1 : 2; };
  for (const Track& t : tracker_.tracks()) {
    if (t.hits < persist || t.missed > 0 || f.time_s - t.last_try_s < RetryWait(t, p) ||
        InCorridor(t))
      continue;
    if (!pick || rank(t) < rank(*pick) ||
        (rank(t) == rank(*pick) && (t.last_try_s < pick->last_try_s ||
                                    (t.last_try_s == pick->last_try_s && t.hits > pick->hits))))
      pick = &t;
  }
  if (!pick) return;
  if (duty > budget) {
    if (!duty_blocked_) out->events.push_back({f.time_s, SkipEvent{SkipWhy::kDutyLimit, {}, duty}});
    duty_blocked_ = true;
    return;
  }
  duty_blocked_ = false;
  hand_ = InHand{};
  InHand& hand = *hand_;
  hand.track = pick->id;
  hand.box = pick->box;
  hand.trigger_frame = f.index;
  hand.trigger_time_s = f.time_s;
  // A candidate near the edge of the view is measured centred: the laser must see the wall on
  // both sides of it, and the outer side may be out of view.
  const double bearing = ColumnBearing(model_, pick->box.x + pick->box.width / 2);  // camera frame
  const int aim = kPanAhead + int(std::lround(std::clamp(bearing + (in.devices.pan - kPanAhead),
                                                         -p.pan_limit_deg, p.pan_limit_deg)));
  // One that failed before is measured centred whatever its place: its wall may have been out of
  // view, and the centred view is the best measurement there is.
  const bool retry = pick->failures > 0 && p.centre_pan && std::abs(bearing) > p.centre_retry_deg;
  hand.centred = (NeedsCentring(pick->box) || retry) && std::abs(aim - in.devices.pan) > 2;
  StateEvent* e = Enter(
      LoopState::kVerify, f.time_s, StateWhy::kPersisted,
      "track " + std::to_string(pick->id) + " persisted " + std::to_string(pick->hits) + " frames",
      out);
  e->trigger_frame = f.index;
  // The candidate's confidence: its smoothed score and how long it has been tracked.
  e->score = std::round(pick->score * 100) / 100;
  e->persistence = std::round(Persistence(*pick, p) * 100) / 100;
  e->confidence = std::round(Confidence(*pick, p) * 100) / 100;
  if (hand.centred) {
    e->centre_pan = aim;
    hand.aiming = true;
    hand.aim_start_s = f.time_s;
    SetPan(aim, out);
    return;
  }
  StartLaser(f, out);
}

void DoorwayLoop::OnLaserFrame(const StepInput& in, StepOutput* out) {
  // Only this pair's own light: commanded on by the loop and reported on since.
  if (!hand_ || hand_->aiming || !laser_commanded_ || !hand_->laser_seen_on_s) return;
  // The exposure must start after the laser was reported on, plus the settle time.
  if ((in.frame->time_s - *hand_->laser_seen_on_s) * 1000 < params_.loop.settle_ms) return;
  Verify(*in.frame, in, out);  // (the laser goes off with this step's commands)
  EndVerification(StateWhy::kVerificationDone, "verification done", in.now_s, out);
}

void DoorwayLoop::Verify(const CameraFrame& on, const StepInput& in, StepOutput* out) {
  const InHand& hand = *hand_;
  if (!last_off_) {  // nothing to pair with (cannot happen once a search frame was seen)
    if (Track* track = tracker_.Find(hand.track)) track->last_try_s = in.now_s;
    return;
  }
  const CameraFrame& off = *last_off_;
  const LoopParams& p = params_.loop;
  // The laser line crosses the whole view, so one flash measures every established candidate
  // seen in the off frame, not only the one it was switched on for: the duty cycle buys more.
  struct Target {
    int track;
    cv::Rect2f box;
  };
  std::vector<Target> targets;
  // Each is measured where the off frame's own detection put it (the smoothed box lags).
  {
    const Track* t = tracker_.Find(hand.track);
    targets.push_back({hand.track, t ? (t->missed == 0 ? t->seen : t->box) : hand.box});
  }
  // (One near the edge of the view is left for its own, centred, measurement.)
  for (const Track& t : tracker_.tracks())
    if (t.id != hand.track && t.missed == 0 && t.hits >= p.persist_frames && !NeedsCentring(t.seen))
      targets.push_back({t.id, t.seen});

  PairMeasurement pair(on.image, off.image, model_, params_);
  bool news = false;
  for (const Target& target : targets) {
    Track* track = tracker_.Find(target.track);
    const bool primary = target.track == hand.track;
    const BoxMeasurement m = pair.Measure(target.box, off_boxes_);
    const Verification& v = m.verification;
    const cv::Rect2f& box = m.box;
    if (primary) {
      last_laser_ = pair.laser(m.aligned);
      last_verification_ = v;
    }
    if (track) track->last_try_s = in.now_s;
    // Bearing from the camera's axis, turned by the pan unit to the chair's frame.
    const double bearing = v.bearing_deg + (in.devices.pan - kPanAhead);
    VerifyEvent ve;
    ve.track = target.track;
    ve.verified = v.verified;
    ve.outcome = v.outcome;
    ve.reason = v.reason;
    ve.box = box;
    ve.on_frame = on.index;
    ve.off_frame = off.index;
    ve.aligned = m.aligned;
    ve.distance_m = v.distance_m;
    ve.bearing_deg = bearing;
    ve.width_m = v.width_m;
    if (!primary) ve.with_track = hand.track;
    out->events.push_back({in.now_s, ve});
    VerifyEvent& logged = std::get<VerifyEvent>(out->events.back().data);
    if (!v.verified) {  // never announced
      if (track) {
        NoteRefusal(track, v, p);
        // A doorway announced before is taken back; with speech on it is said again once
        // confirmed again (speech has said it no longer holds).
        if (Doorway* d = track->doorway >= 0 ? memory_.Find(track->doorway) : nullptr;
            d && d->announcements > 0) {
          out->events.push_back({in.now_s, WithdrawEvent{d->id, v.reason}});
          if (params_.notify.speech) {
            d->announced_direction.reset();
            d->announced_class.clear();
          }
        }
        // Its doorway failed now: any news of it still waiting for the glove is dropped.
        std::erase_if(pending_, [&](const Pending& x) { return x.news.doorway == track->doorway; });
      }
      failed_.push_back({box, in.now_s, track ? track->failures : 1, off_vp_u_, SpansCorridor(v)});
      continue;
    }
    if (track) {
      track->verified = true;
      track->failures = 0;
      track->weak_m = 0;
    }
    Doorway& d = memory_.Observe(v.distance_m, bearing, in.now_s, p);
    if (track) track->doorway = d.id;
    logged.doorway = d.id;
    if (v.distance_m > p.announce_max_m) {
      out->events.push_back({in.now_s, SkipEvent{SkipWhy::kBeyondAnnounce, d.id, {}}});
      continue;
    }
    const devices::Direction dir = devices::DirectionOfBearing(bearing);
    if (d.Said(dir, DistanceClass(v.distance_m, p))) continue;
    if (!Notifiable(in)) {
      out->events.push_back({in.now_s, SkipEvent{SkipWhy::kGloveNotConnected, d.id, {}}});
      continue;
    }
    // Due: announced now, or from the memory as soon as the glove has finished its pattern.
    std::erase_if(pending_, [&](const Pending& x) { return x.news.doorway == d.id; });
    Announcement a;
    a.doorway = d.id;
    a.width_m = v.width_m;
    // Latency runs from the frame the verification was decided on (before any centring).
    a.trigger_frame = hand.trigger_frame;
    a.trigger_time_s = hand.trigger_time_s;
    a.centred = hand.centred;
    a.measured_frame = off.index;
    a.measured_distance_m = v.distance_m;
    a.measured_bearing_deg = bearing;
    pending_.push_back({a, in.now_s});
    news = true;
  }
  if (news) AnnouncePending(in, out);
}

void DoorwayLoop::AnnouncePending(const StepInput& in, StepOutput* out) {
  const bool glove = params_.notify.glove && in.devices.glove_ok;
  // One glove pattern at a time; speech alone takes the news at once (its queue orders it).
  if (pending_.empty() || !Notifiable(in) || (glove && in.now_s < glove_busy_until_s_)) return;
  const LoopParams& p = params_.loop;
  // Where each doorway is now, followed from its measurement at the chair's speed; one passed
  // or forgotten meanwhile is not announced. The nearest goes first.
  struct Now {
    size_t i;
    Doorway* d;
    double distance_m, bearing_deg;
  };
  std::optional<Now> pick;
  for (size_t i = 0; i < pending_.size();) {
    Doorway* d = memory_.Find(pending_[i].news.doorway);
    const double z = d ? d->z - p.chair_speed * (in.now_s - d->seen_s) : 0;
    if (z <= 0) {
      out->events.push_back(
          {in.now_s, SkipEvent{SkipWhy::kPassedBeforeGlove, pending_[i].news.doorway, {}}});
      pending_.erase(pending_.begin() + std::ptrdiff_t(i));
      continue;
    }
    const Now n{i, d, std::hypot(d->x, z), RadToDeg(std::atan2(d->x, z))};
    if (!pick || n.distance_m < pick->distance_m) pick = n;
    ++i;
  }
  if (!pick) return;
  const Pending x = pending_[pick->i];
  pending_.erase(pending_.begin() + std::ptrdiff_t(pick->i));
  Doorway& d = *pick->d;
  Announcement a = x.news;
  a.time_s = in.now_s;
  a.distance_m = pick->distance_m;
  a.bearing_deg = pick->bearing_deg;
  a.direction = devices::DirectionOfBearing(a.bearing_deg);
  a.distance_class = DistanceClass(a.distance_m, p);
  if (d.Said(a.direction, a.distance_class)) return;
  a.waited_s = in.now_s - x.verified_s;
  d.announced_direction = a.direction;
  d.announced_class = a.distance_class;
  ++d.announcements;
  if (glove) {
    const protocol::GlovePattern pattern = devices::DoorwayAnnouncement(a.direction, a.distance_m);
    glove_busy_until_s_ = in.now_s + pattern.TotalMs() / 1000.0;
    out->commands.push_back(GloveCommand{pattern, a});
  }
  AnnounceEvent ae;
  ae.doorway = a.doorway;
  ae.text = a.Text();
  ae.direction = devices::DirectionName(a.direction);
  ae.distance_class = a.distance_class;
  ae.distance_m = a.distance_m;
  ae.bearing_deg = a.bearing_deg;
  ae.width_m = a.width_m;
  ae.repeat = d.announcements > 1;
  ae.trigger_frame = a.trigger_frame;
  ae.centred = a.centred;
  ae.waited_ms = std::round(a.waited_s * 1000);
  out->events.push_back({in.now_s, ae});
  out->announcement = a;
}

}  // namespace lintel::loop
