// The loop's state machine with the synthetic world and a model of the controller in the
// same thread (laser 30 ms after its command, reported when it switches): deterministic,
// no clock, no ptys. The end-to-end runs over ptys are in loop_e2e_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>

#include "core/laser/laser_frame.h"
#include "core/loop/doorway_loop.h"
#include "core/loop/doorway_memory.h"
#include "core/loop/pan_geometry.h"
#include "core/loop/tracker.h"
#include "core/params/params.h"
#include "core/sim/scene_json.h"
#include "core/simlab/loop_score.h"
#include "core/simlab/sim_capture.h"
#include "core/sources/sim_source.h"
#include "core/util/angles.h"

namespace lintel::loop {
namespace {

// The world, the camera and the controller, stepped frame by frame at the scene's rate.
class Bench {
 public:
  explicit Bench(const std::string& scene, DetectorParams params = {}) : params_(params) {
    std::string error;
    sim_ = OpenSimSource("sim:" + scene, {}, &error);
    EXPECT_TRUE(sim_) << error;
    machine_ = std::make_unique<DoorwayLoop>(params_, SimTrueModel());
    view_.controller_ok = view_.glove_ok = true;
    view_.laser_on = false;
  }
  // One camera period: the controller's reports, then a frame (unless the camera stalls).
  std::vector<StepOutput> Frame(bool camera = true) {
    std::vector<StepOutput> outs;
    const double period = 1.0 / sim_->Fps();
    // Between frames: steps every 10 ms, as the runner polls the devices.
    for (int k = 0; k < 6; ++k) {
      now_ += period / 7;
      Devices();
      outs.push_back(Apply(machine_->Step({now_, std::nullopt, view_})));
    }
    now_ += period / 7;
    Devices();
    StepInput in{now_, std::nullopt, view_};
    if (camera && index_ < sim_->FrameCount()) {
      sim::FrameTruth truth;
      in.frame = CameraFrame{now_, index_,
                             sim_->RenderFrame(index_, laser_actual_, pan_ - 180, 0, &truth)};
      last_truth_ = truth;
      ++index_;
    }
    outs.push_back(Apply(machine_->Step(in)));
    return outs;
  }
  bool done() const { return index_ >= sim_->FrameCount(); }
  const sim::FrameTruth& last_truth() const { return last_truth_; }
  // What the ground truth has nearest an announcement, in the chair's frame (within 0.7 m).
  std::optional<sim::ObjectKind> TruthAt(const Announcement& a) {
    sim::FrameTruth truth;
    sim_->RenderFrame(a.measured_frame, false, &truth);
    const double r = DegToRad(1);
    const double ax = a.measured_distance_m * std::sin(a.measured_bearing_deg * r);
    const double az = a.measured_distance_m * std::cos(a.measured_bearing_deg * r);
    std::optional<sim::ObjectKind> best;
    double best_d = 0.7;
    for (const auto& o : truth.objects) {
      const double d = std::hypot(ax - o.distance_m * std::sin(o.bearing_deg * r),
                                  az - o.distance_m * std::cos(o.bearing_deg * r));
      if (d < best_d) best_d = d, best = o.kind;
    }
    return best;
  }
  DeviceView& view() { return view_; }
  DoorwayLoop& machine() { return *machine_; }
  bool laser_dead = false;  // the driver ignores its commands
  bool pan_stuck = false;   // the pan servo does not move
  double now() const { return now_; }

 private:
  void Devices() {
    Slew(1.0 / sim_->Fps() / 7);
    if (switch_at_ >= 0 && now_ >= switch_at_) {
      laser_actual_ = laser_target_;
      switch_at_ = -1;
    }
    if (view_.controller_ok) {
      view_.laser_on = laser_actual_;
      view_.last_report_s = now_;
    }
  }
  StepOutput Apply(StepOutput out) {
    for (const Command& c : out.commands) {
      if (const auto* laser = std::get_if<LaserCommand>(&c);
          laser && !laser_dead && view_.controller_ok) {
        laser_target_ = laser->on;
        switch_at_ = now_ + 0.030;
      }
      if (const auto* pan = std::get_if<PanCommand>(&c); pan && view_.controller_ok && !pan_stuck)
        pan_target_ = pan->pan;
    }
    return out;
  }
  void Slew(double dt) {  // the pan servo at 90 deg/s, reported in whole degrees
    const double step = 90 * dt;
    pan_ += std::clamp(pan_target_ - pan_, -step, step);
    if (view_.controller_ok) view_.pan = int(std::lround(pan_));
  }
  DetectorParams params_;
  std::unique_ptr<SimSource> sim_;
  std::unique_ptr<DoorwayLoop> machine_;
  DeviceView view_;
  double now_ = 100;
  int index_ = 0;
  bool laser_actual_ = false, laser_target_ = false;
  double pan_ = 180, pan_target_ = 180;  // protocol degrees
  double switch_at_ = -1;
  sim::FrameTruth last_truth_;
};

bool HasEvent(const std::vector<StepOutput>& outs, const std::string& kind,
              const std::string& text = "") {
  for (const auto& o : outs)
    for (const auto& e : o.events)
      if (e.Kind() == kind && e.ToJson().dump().find(text) != std::string::npos) return true;
  return false;
}
bool CommandsLaserOff(const std::vector<StepOutput>& outs) {
  for (const auto& o : outs)
    for (const auto& c : o.commands)
      if (const auto* laser = std::get_if<LaserCommand>(&c); laser && !laser->on) return true;
  return false;
}

TEST(Tracker, KeepsIdentityThroughJitterAndEndsUnseenTracks) {
  LoopParams p;
  Tracker t;
  t.Update({cv::Rect2f(100, 50, 60, 300)}, 0, p);
  for (int i = 1; i < 5; ++i) t.Update({cv::Rect2f(100.f + float(i % 2) * 4, 52, 58, 298)}, i, p);
  ASSERT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.tracks()[0].id, 1);
  EXPECT_EQ(t.tracks()[0].hits, 5);
  EXPECT_NEAR(t.tracks()[0].box.x, 101, 2.5);  // smoothed between 100 and 104
  // A second candidate elsewhere is a second track; the first ends after 4 missed frames.
  for (int i = 5; i < 10; ++i) t.Update({cv::Rect2f(400, 50, 60, 300)}, i, p);
  ASSERT_EQ(t.tracks().size(), 1u);
  EXPECT_EQ(t.tracks()[0].id, 2);
}

TEST(Tracker, ConfidenceIsTheSmoothedScoreTimesPersistence) {
  LoopParams p;
  p.persist_frames = 4;
  p.smoothing = 0.5;
  Tracker t;
  t.Update({cv::Rect2f(100, 50, 60, 300)}, 0, p, {0.8f});
  EXPECT_FLOAT_EQ(t.tracks()[0].score, 0.8f);
  EXPECT_FLOAT_EQ(Persistence(t.tracks()[0], p), 0.25f);
  EXPECT_FLOAT_EQ(Confidence(t.tracks()[0], p), 0.2f);
  t.Update({cv::Rect2f(101, 50, 60, 300)}, 1, p, {0.4f});
  EXPECT_FLOAT_EQ(t.tracks()[0].score, 0.6f);  // halfway, as the box is smoothed
  for (int i = 2; i < 6; ++i) t.Update({cv::Rect2f(101, 50, 60, 300)}, i, p, {0.6f});
  EXPECT_FLOAT_EQ(Persistence(t.tracks()[0], p), 1.f);  // capped once persistent
  EXPECT_FLOAT_EQ(Confidence(t.tracks()[0], p), 0.6f);
}

TEST(PanGeometry, AColumnTurnsWithTheCameraAsTheRendererSeesIt) {
  const LaserModel model = SimTrueModel();
  EXPECT_NEAR(ColumnBearing(model, model.cx), 0, 1e-9);
  EXPECT_NEAR(ColumnBearing(model, -0.5), 30, 0.1);  // the left edge of a 60 degree view
  for (double u : {10.0, 200.0, 500.0}) {
    EXPECT_NEAR(TurnedColumn(model, TurnedColumn(model, u, 17), -17), u, 1e-6);
    EXPECT_NEAR(TurnedColumn(model, u, ColumnBearing(model, u)), model.cx, 1e-6);  // centred
  }
  // The synthetic camera turned 15 degrees left: each door's jambs are where TurnedBox says.
  std::string error;
  auto sim = OpenSimSource("sim:corridor", {}, &error);
  ASSERT_TRUE(sim) << error;
  sim::FrameTruth ahead, turned;
  sim->RenderFrame(40, false, 0, 0, &ahead);
  sim->RenderFrame(40, false, 15, 0, &turned);
  int compared = 0;
  for (size_t i = 0; i < ahead.objects.size(); ++i) {
    const auto& a = ahead.objects[i];
    const auto& b = turned.objects[i];
    if (a.kind != sim::ObjectKind::kDoor || a.visible_fraction < 0.9 || b.visible_fraction < 0.9)
      continue;
    const cv::Rect2f predicted = TurnedBox(model, cv::Rect2f(a.bbox), 15);
    EXPECT_NEAR(predicted.x, b.bbox.x, 1.0) << a.label;
    EXPECT_NEAR(predicted.x + predicted.width, b.bbox.x + b.bbox.width, 1.0) << a.label;
    ++compared;
  }
  EXPECT_GE(compared, 2);
}

TEST(DoorwayMemory, FollowsADoorwayAsTheChairApproachesAndTellsNeighboursApart) {
  LoopParams p;  // chair_speed 0.8 m/s
  DoorwayMemory m;
  const int a = m.Observe(3.5, 18, 0, p).id;    // left, about 3.3 m ahead
  EXPECT_EQ(m.Observe(2.7, 23, 1.0, p).id, a);  // a second later, 0.8 m nearer: the same
  const int b = m.Observe(4.6, 14, 1.0, p).id;  // further along the same wall: another
  EXPECT_NE(b, a);
  EXPECT_NE(m.Observe(2.7, -23, 1.0, p).id, a);  // the mirror image across the corridor
  m.Forget(10, p);                               // passed: behind the chair now
  EXPECT_TRUE(m.doorways().empty());
}

TEST(DoorwayLoop, AnnouncesOnlyWhatTheLaserVerifiedAndSaysEachDoorwayOnce) {
  Bench bench("corridor");
  int announcements = 0, waited = 0;
  std::map<int, std::set<std::string>> said;
  std::map<int, double> verified_at;  // doorway -> when its last verification said yes
  double glove_free_s = -1e9;
  while (!bench.done()) {
    for (const StepOutput& o : bench.Frame()) {
      for (const auto& e : o.events)
        if (const auto* v = e.As<VerifyEvent>(); v && v->verified) {
          EXPECT_EQ(v->outcome, VerifyOutcome::kVerified);
          ASSERT_TRUE(v->doorway);
          verified_at[*v->doorway] = e.time_s;
        }
      for (const auto& c : o.commands) {
        const auto* glove = std::get_if<GloveCommand>(&c);
        if (!glove) continue;
        ++announcements;
        ASSERT_TRUE(o.announcement);
        const Announcement& a = glove->announcement;
        EXPECT_EQ(a.doorway, o.announcement->doorway) << "the pattern tells another doorway";
        // Told only of a doorway the laser verified, lately; one pattern at a time.
        ASSERT_TRUE(verified_at.count(a.doorway))
            << "a glove command for a doorway never verified: " << a.Text();
        EXPECT_NEAR(a.waited_s, a.time_s - verified_at[a.doorway], 1e-9);
        EXPECT_LT(a.waited_s, 2.5) << a.Text();
        EXPECT_GE(a.time_s, glove_free_s) << "a pattern sent over the last one: " << a.Text();
        glove_free_s = a.time_s + glove->pattern.TotalMs() / 1000.0;
        waited += a.waited_s > 0;
        const std::string cls = std::string(devices::DirectionName(a.direction)) + a.distance_class;
        EXPECT_TRUE(said[a.doorway].insert(cls).second) << "said twice: " << a.Text();
      }
      EXPECT_LE(bench.machine().Duty(bench.now()), 0.2 + 1e-9);
      for (const auto& e : o.events) {
        const auto* s = e.As<StateEvent>();
        if (!s || !s->trigger_frame) continue;
        // A verification starts from a persistent candidate and says how confident it is.
        EXPECT_EQ(s->why, StateWhy::kPersisted);
        EXPECT_EQ(s->persistence, 1.0) << e.ToJson().dump();
        EXPECT_GT(s->confidence, 0.3) << e.ToJson().dump();
        EXPECT_LE(s->confidence, 1.0) << e.ToJson().dump();
      }
    }
  }
  EXPECT_GE(announcements, 6);
  EXPECT_GE(waited, 1);  // some news waited for the glove (doorways come faster than patterns)
  EXPECT_FALSE(bench.machine().laser_commanded());
}

TEST(DoorwayLoop, CentresADoorwayAtTheEdgeOfTheViewAndTurnsBack) {
  // The junction's first doorway is 2 m ahead on the left: its outer jamb is out of view.
  Bench bench("junction");
  std::vector<StepOutput> outs;
  for (int i = 0; i < 40 && !HasEvent(outs, "announce"); ++i)
    for (auto& o : bench.Frame()) outs.push_back(o);
  std::optional<int> aim;
  for (const auto& o : outs)
    for (const auto& c : o.commands)
      if (const auto* pan = std::get_if<PanCommand>(&c); pan && pan->pan != 180 && !aim)
        aim = pan->pan;
  ASSERT_TRUE(aim) << "no centring";
  EXPECT_GT(*aim, 195);  // to the left
  EXPECT_LE(*aim, 180 + 60);
  ASSERT_TRUE(HasEvent(outs, "aimed"));
  ASSERT_TRUE(HasEvent(outs, "announce", "on the left"));
  const Announcement* a = nullptr;
  for (const auto& o : outs)
    if (o.announcement) a = &*o.announcement;
  EXPECT_TRUE(a->centred);
  EXPECT_EQ(bench.TruthAt(*a), std::optional(sim::ObjectKind::kDoor));
  // Home again after the verification, and the search goes on.
  for (int i = 0; i < 10; ++i) bench.Frame();
  EXPECT_EQ(bench.view().pan, 180);
  EXPECT_EQ(bench.machine().state(), LoopState::kSearch);
}

TEST(DoorwayLoop, NeverAnnouncesATrap) {
  for (const char* scene : {"cabinet", "stripe", "bulletin_board"}) {
    Bench bench(scene);
    int verifications = 0, announcements = 0;
    while (!bench.done()) {
      for (const StepOutput& o : bench.Frame()) {
        for (const auto& e : o.events) verifications += e.As<VerifyEvent>() != nullptr;
        // Each trap scene has one real doorway too: only it may be announced.
        if (o.announcement) {
          ++announcements;
          EXPECT_EQ(bench.TruthAt(*o.announcement), std::optional(sim::ObjectKind::kDoor))
              << scene << ": " << o.announcement->Text();
        }
      }
    }
    EXPECT_GT(verifications, 3) << scene;
    EXPECT_LE(announcements, 2) << scene;
  }
}

TEST(DoorwayLoop, AControllerLostMidVerificationLeavesTheLaserOffAndTheLoopResumes) {
  Bench bench("corridor");
  std::vector<StepOutput> outs;
  for (int i = 0; i < 200 && bench.machine().state() != LoopState::kVerify; ++i) bench.Frame();
  ASSERT_EQ(bench.machine().state(), LoopState::kVerify);
  bench.view().controller_ok = false;
  outs = bench.Frame();
  EXPECT_EQ(bench.machine().state(), LoopState::kSafe);
  EXPECT_FALSE(bench.machine().laser_commanded());
  EXPECT_TRUE(CommandsLaserOff(outs));
  EXPECT_TRUE(HasEvent(outs, "fault", "controller link lost"));
  EXPECT_TRUE(HasEvent(outs, "verify", "abandoned: controller link lost"));
  // The same as values: what the runner and run mode act on.
  bool fault = false, abandoned = false;
  for (const auto& o : outs)
    for (const auto& e : o.events) {
      if (const auto* f = e.As<FaultEvent>()) fault |= f->kind == FaultKind::kControllerLost;
      if (const auto* v = e.As<VerifyEvent>())
        abandoned |= v->end == VerifyEnd::kAbandoned && !v->verified;
    }
  EXPECT_TRUE(fault);
  EXPECT_TRUE(abandoned);
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(HasEvent(bench.Frame(), "announce"));  // nothing while safe
  bench.view().controller_ok = true;
  outs = bench.Frame();
  EXPECT_TRUE(HasEvent(outs, "state", "devices back"));
  EXPECT_NE(bench.machine().state(), LoopState::kSafe);
}

TEST(DoorwayLoop, AStalledCameraIsNoticedAndFramesBringItBack) {
  Bench bench("corridor");
  for (int i = 0; i < 10; ++i) bench.Frame();
  std::vector<StepOutput> outs;
  for (int i = 0; i < 20; ++i)  // 20 periods without a frame: 1.3 s
    for (auto& o : bench.Frame(false)) outs.push_back(o);
  EXPECT_TRUE(HasEvent(outs, "fault", "camera stalled"));
  EXPECT_EQ(bench.machine().state(), LoopState::kSafe);
  EXPECT_FALSE(bench.machine().laser_commanded());
  EXPECT_TRUE(HasEvent(bench.Frame(), "state", "devices back"));
}

TEST(DoorwayLoop, AVerificationThatNeverSeesTheLaserTimesOutWithTheLaserOff) {
  Bench bench("corridor");
  bench.laser_dead = true;
  std::vector<StepOutput> outs;
  for (int i = 0; i < 200 && !HasEvent(outs, "verify"); ++i)
    for (auto& o : bench.Frame()) outs.push_back(o);
  EXPECT_TRUE(HasEvent(outs, "verify", "timed out: the controller did not report the laser on"));
  EXPECT_TRUE(CommandsLaserOff(outs));
  EXPECT_FALSE(bench.machine().laser_commanded());
  EXPECT_FALSE(HasEvent(outs, "announce"));
  EXPECT_EQ(bench.machine().state(), LoopState::kSearch);
}

TEST(DoorwayLoop, WithoutTheGloveAVerifiedDoorwayIsNotAnnounced) {
  Bench bench("corridor");
  bench.view().glove_ok = false;
  std::vector<StepOutput> outs;
  while (!bench.done() && !HasEvent(outs, "skip", "glove not connected"))
    for (auto& o : bench.Frame()) outs.push_back(o);
  EXPECT_TRUE(HasEvent(outs, "skip", "glove not connected"));
  for (const auto& o : outs)
    for (const auto& c : o.commands) EXPECT_FALSE(std::holds_alternative<GloveCommand>(c));
}

TEST(DoorwayLoop, APanUnitThatDoesNotTurnAbandonsTheCentringWithTheLaserOff) {
  Bench bench("junction");
  bench.pan_stuck = true;
  std::vector<StepOutput> outs;
  for (int i = 0; i < 60 && !HasEvent(outs, "verify", "pan unit did not reach"); ++i)
    for (auto& o : bench.Frame()) outs.push_back(o);
  ASSERT_TRUE(HasEvent(outs, "verify", "timed out: the pan unit did not reach"));
  for (const auto& o : outs)
    for (const auto& c : o.commands)
      EXPECT_FALSE(std::holds_alternative<LaserCommand>(c) && std::get<LaserCommand>(c).on)
          << "laser on before aimed";
  EXPECT_FALSE(bench.machine().laser_commanded());
  EXPECT_EQ(bench.machine().state(), LoopState::kSearch);
  // The search goes on straight ahead (frames count again once the pan is home).
  bench.pan_stuck = false;
  outs.clear();
  for (int i = 0; i < 60 && !HasEvent(outs, "verify"); ++i)
    for (auto& o : bench.Frame()) outs.push_back(o);
  EXPECT_TRUE(HasEvent(outs, "verify"));
}

TEST(DoorwayLoop, TheDutyCycleLimitHoldsWhateverTheCandidates) {
  DetectorParams p;
  p.loop.laser_duty_max = 0.08;  // tight: about five verifications per 10 s
  p.loop.reverify_s = 0.2;
  Bench bench("corridor", p);
  std::vector<StepOutput> outs;
  double worst = 0;
  while (!bench.done()) {
    for (auto& o : bench.Frame()) outs.push_back(o);
    worst = std::max(worst, bench.machine().Duty(bench.now()));
  }
  EXPECT_LE(worst, 0.08 + 1e-9);
  EXPECT_TRUE(HasEvent(outs, "skip", "duty cycle"));
}

// Once loop.reserve_from of the duty limit is spent, only long-tracked candidates get the
// laser: every verification decided above it is of a track seen loop.reserve_persist_frames.
TEST(DoorwayLoop, TheRestOfTheDutyBudgetGoesToLongTrackedCandidates) {
  DetectorParams p;
  p.loop.reserve_persist_frames = 12;
  const double reserve = p.loop.reserve_from * p.loop.laser_duty_max;
  Bench bench("glossy_corridor", p);
  int above = 0, below = 0;
  while (!bench.done()) {
    const double duty = bench.machine().Duty(bench.now());
    for (const StepOutput& o : bench.Frame())
      for (const LoopEvent& e : o.events) {
        const auto* s = e.As<StateEvent>();
        if (!s || s->to != LoopState::kVerify) continue;
        int track = 0, hits = 0;
        ASSERT_EQ(std::sscanf(s->text.c_str(), "track %d persisted %d", &track, &hits), 2);
        // (The duty only falls while the loop searches: it was at most `duty` then.)
        if (bench.machine().Duty(e.time_s) > reserve) {
          ++above;
          EXPECT_GE(hits, 12) << s->text << " at duty " << duty;
        } else {
          ++below;
        }
      }
  }
  EXPECT_GT(above, 0);  // the scene does spend that much (else this shows nothing)
  EXPECT_GT(below, 0);
}

// Every built-in scene through the loop in simulated time (no clock), scored against the
// ground truth by the loop's own scorer: every doorway the chair passes within 3 m is
// announced, and no trap, nothing, duplicate or wrong side is.
class EveryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScene, AnnouncesEveryDoorwayPassedWithin3mAndNothingElse) {
  const DetectorParams params;
  Bench bench(GetParam(), params);
  LoopScorer scorer(params.verify.min_width, params.verify.max_width);
  int announcements = 0;
  while (!bench.done()) {
    const std::vector<StepOutput> outs = bench.Frame();
    scorer.OnFrame(bench.last_truth());
    for (const StepOutput& o : outs)
      if (o.announcement) {
        scorer.OnAnnouncement(*o.announcement);
        ++announcements;
      }
  }
  const LoopScore s = scorer.Finish();
  std::string missed;
  for (const auto& m : s.missed) missed += m + "; ";
  std::printf("%s: %d of %d doorways announced, %d announcements\n", GetParam().c_str(),
              s.doors_announced, s.doors_passed, announcements);
  EXPECT_EQ(s.doors_announced, s.doors_passed) << "missed: " << missed;
  EXPECT_EQ(s.trap_announcements, 0);
  EXPECT_EQ(s.false_announcements, 0);
  EXPECT_EQ(s.duplicate_announcements, 0);
  EXPECT_EQ(s.wrong_side, 0);
}

// How far the result above rests on the default values: every scene again with one loop
// parameter moved a little each way. A measurement, not a check (about 7 minutes on two
// cores), so it runs only when asked: LINTEL_LOOP_SWEEP=1. It prints one line per run.
TEST(LoopSweep, EverySceneWithEachLoopParameterMoved) {
  if (!std::getenv("LINTEL_LOOP_SWEEP")) GTEST_SKIP() << "set LINTEL_LOOP_SWEEP=1 to measure";
  using Change = std::function<void(LoopParams&)>;
  const std::vector<std::pair<std::string, Change>> changes = {
      {"default", [](LoopParams&) {}},
      {"reverify_s 1.2", [](LoopParams& p) { p.reverify_s = 1.2; }},
      {"reverify_s 1.8", [](LoopParams& p) { p.reverify_s = 1.8; }},
      {"persist_frames 2", [](LoopParams& p) { p.persist_frames = 2; }},
      {"persist_frames 4", [](LoopParams& p) { p.persist_frames = 4; }},
      {"settle_ms 20", [](LoopParams& p) { p.settle_ms = 20; }},
      {"pan_settle_ms 90", [](LoopParams& p) { p.pan_settle_ms = 90; }},
      {"laser_duty_max 0.18", [](LoopParams& p) { p.laser_duty_max = 0.18; }},
      {"smoothing 0.4", [](LoopParams& p) { p.smoothing = 0.4; }},
      {"retry_nearer 0", [](LoopParams& p) { p.retry_nearer = 0; }},
      {"reserve_persist_frames 1", [](LoopParams& p) { p.reserve_persist_frames = 1; }},
      {"reserve_persist_frames 9", [](LoopParams& p) { p.reserve_persist_frames = 9; }},
  };
  int passed = 0, announced = 0, unsafe = 0;
  for (const auto& [name, change] : changes)
    for (const std::string& scene : sim::BuiltinSceneNames()) {
      DetectorParams params;
      change(params.loop);
      Bench bench(scene, params);
      LoopScorer scorer(params.verify.min_width, params.verify.max_width);
      while (!bench.done()) {
        const std::vector<StepOutput> outs = bench.Frame();
        scorer.OnFrame(bench.last_truth());
        for (const StepOutput& o : outs)
          if (o.announcement) scorer.OnAnnouncement(*o.announcement);
      }
      const LoopScore s = scorer.Finish();
      std::string missed;
      for (const auto& m : s.missed) missed += " " + m + ";";
      std::printf("%-26s %-16s %2d of %2d, traps %d, nothing %d, duplicates %d%s\n", name.c_str(),
                  scene.c_str(), s.doors_announced, s.doors_passed, s.trap_announcements,
                  s.false_announcements, s.duplicate_announcements, missed.c_str());
      passed += s.doors_passed;
      announced += s.doors_announced;
      unsafe += s.trap_announcements + s.false_announcements + s.duplicate_announcements;
    }
  std::printf("all runs: %d of %d doorways announced, %d traps, nothing or duplicates\n", announced,
              passed, unsafe);
  EXPECT_EQ(unsafe, 0);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, EveryScene, ::testing::ValuesIn(sim::BuiltinSceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& scene) {
                           return scene.param;
                         });

}  // namespace
}  // namespace lintel::loop
