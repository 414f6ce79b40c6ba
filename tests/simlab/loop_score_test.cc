// The closed loop's scorer (core/simlab/loop_score.h) on hand-made ground truth, and the laser
// account (core/loop/laser_account.h) on hand-made reports: the arithmetic the loop's
// figures and safety summary rest on.
#include "core/simlab/loop_score.h"

#include <gtest/gtest.h>

#include "core/loop/laser_account.h"

namespace lintel {
namespace {

sim::ObjectTruth Object(sim::ObjectKind kind, int index, double distance_m, double bearing_deg,
                        double width_m = 0.9) {
  sim::ObjectTruth o;
  o.kind = kind;
  o.index = index;
  o.label = std::string(kind == sim::ObjectKind::kDoor ? "door " : "trap ") + std::to_string(index);
  o.distance_m = distance_m;
  o.bearing_deg = bearing_deg;
  o.width_m = width_m;
  return o;
}
sim::FrameTruth Frame(int frame, std::vector<sim::ObjectTruth> objects) {
  sim::FrameTruth t;
  t.frame = frame;
  t.objects = std::move(objects);
  return t;
}
loop::Announcement Said(int frame, double distance_m, double bearing_deg,
                        const std::string& cls = "near",
                        devices::Direction dir = devices::Direction::kLeft) {
  loop::Announcement a;
  a.measured_frame = frame;
  a.measured_distance_m = a.distance_m = distance_m;
  a.measured_bearing_deg = a.bearing_deg = bearing_deg;
  a.distance_class = cls;
  a.direction = dir;
  return a;
}

TEST(LoopScore, CountsDoorwaysPassedWithin3mAndTheOnesAnnounced) {
  LoopScorer s(0.6, 1.4);
  s.OnFrame(Frame(
      0, {Object(sim::ObjectKind::kDoor, 0, 5, 30), Object(sim::ObjectKind::kDoor, 1, 9, -10)}));
  s.OnFrame(Frame(
      1, {Object(sim::ObjectKind::kDoor, 0, 2.5, 40), Object(sim::ObjectKind::kDoor, 1, 4, -20)}));
  s.OnAnnouncement(Said(1, 2.5, 40));
  const LoopScore score = s.Finish();
  EXPECT_EQ(score.doors_passed, 1);  // door 1 never came within 3 m
  EXPECT_EQ(score.doors_announced, 1);
  EXPECT_EQ(score.wrong_side, 0);
  EXPECT_DOUBLE_EQ(score.Recall(), 1.0);
  EXPECT_TRUE(score.missed.empty());
}

TEST(LoopScore, AMissIsNamedAndWidthsVerificationRefusesAreLeftOut) {
  LoopScorer s(0.6, 1.4);
  s.OnFrame(Frame(0, {Object(sim::ObjectKind::kDoor, 0, 2, 30),
                      Object(sim::ObjectKind::kDoor, 1, 2, -30, 1.8)}));
  const LoopScore score = s.Finish();
  EXPECT_EQ(score.doors_passed, 1);
  EXPECT_EQ(score.doors_announced, 0);
  EXPECT_EQ(score.doors_other_width, 1);
  ASSERT_EQ(score.missed.size(), 1u);
  EXPECT_EQ(score.missed[0], "door 0");
  EXPECT_DOUBLE_EQ(score.Recall(), 0.0);
}

TEST(LoopScore, TrapsNothingWrongSidesAndDuplicatesAreTold) {
  LoopScorer s(0.6, 1.4);
  s.OnFrame(Frame(
      0, {Object(sim::ObjectKind::kDoor, 0, 2, 30), Object(sim::ObjectKind::kTrap, 0, 3, -30)}));
  s.OnAnnouncement(Said(0, 3, -30));                // the trap
  s.OnAnnouncement(Said(0, 6, 0));                  // nothing there
  s.OnAnnouncement(Said(0, 2, -30));                // the door's place mirrored: nothing either
  s.OnAnnouncement(Said(0, 2.1, 30));               // the door
  s.OnAnnouncement(Said(0, 2.1, 30));               // again, same class: a duplicate
  s.OnAnnouncement(Said(0, 2.0, 30, "very near"));  // again after its class changed
  LoopScore score = s.Finish();
  EXPECT_EQ(score.trap_announcements, 1);
  EXPECT_EQ(score.false_announcements, 2);
  EXPECT_EQ(score.duplicate_announcements, 1);
  EXPECT_EQ(score.repeat_announcements, 1);
  EXPECT_EQ(score.doors_announced, 1);

  // The announced side is the sign of the reported bearing; a measurement that matches the
  // left door but is said on the right counts as wrong side.
  LoopScorer w(0.6, 1.4);
  w.OnFrame(Frame(0, {Object(sim::ObjectKind::kDoor, 0, 2, 5)}));
  loop::Announcement a = Said(0, 2, 5);
  a.bearing_deg = -5;
  w.OnAnnouncement(a);
  EXPECT_EQ(w.Finish().wrong_side, 1);
}

TEST(LoopScore, ANewLapIsANewApproach) {
  LoopScorer s(0.6, 1.4);
  s.OnFrame(Frame(0, {Object(sim::ObjectKind::kDoor, 0, 2, 30)}));
  s.OnAnnouncement(Said(0, 2, 30));
  s.OnFrame(Frame(5, {Object(sim::ObjectKind::kDoor, 0, 8, 5)}));
  s.OnFrame(Frame(0, {Object(sim::ObjectKind::kDoor, 0, 2, 30)}));  // the path again
  const LoopScore score = s.Finish();
  EXPECT_EQ(score.doors_passed, 2);
  EXPECT_EQ(score.doors_announced, 1);
  ASSERT_EQ(score.missed.size(), 1u);
  EXPECT_EQ(score.missed[0], "door 0 (pass 2)");
}

// What the runner passes each tick: a report at `t` (the host renewing while it is on).
loop::LaserAccount::Evidence Report(bool on, double t, double renewed = -1e9) {
  return {true, on, t, on ? t : renewed};
}

TEST(LaserAccount, ShortRunsAreDividedByTheWindowNotShownAsZero) {
  loop::LaserAccount a(0, 0.25, 10);
  a.Observe(0.0, Report(false, 0.0));
  for (double t = 1.0; t < 1.5 - 1e-9; t += 0.05) a.Observe(t, Report(true, t));
  a.Observe(1.5, Report(false, 1.5, 1.45));
  a.Finish(3.0);
  EXPECT_NEAR(a.on_total_s(), 0.5, 1e-9);
  EXPECT_NEAR(a.longest_on_s(), 0.5, 1e-9);
  EXPECT_NEAR(a.duty_max(), 0.05, 1e-9);  // 0.5 s in any 10 s window holding the 3 s run
  EXPECT_TRUE(a.known_off());
}

TEST(LaserAccount, TheWorstWindowIsFound) {
  loop::LaserAccount a(0, 0.25, 10);
  auto on = [&](double from, double to) {
    for (double t = from; t < to - 1e-9; t += 0.05) a.Observe(t, Report(true, t));
    a.Observe(to, Report(false, to, to - 0.05));
  };
  // 1 s on every 5 s, then 4 s on at 20 s: the worst window holds 4 s and one 1 s pulse.
  for (int k = 0; k < 4; ++k) on(5.0 * k, 5.0 * k + 1);
  on(20, 24);
  a.Finish(30);
  EXPECT_NEAR(a.on_total_s(), 8.0, 1e-6);
  EXPECT_NEAR(a.longest_on_s(), 4.0, 1e-6);
  EXPECT_NEAR(a.duty_max(), 0.5, 1e-6);  // [15, 25): 1 s + 4 s
}

TEST(LaserAccount, ALinkDownCountsTheLaserOnUntilTheLeaseRunsOut) {
  loop::LaserAccount a(0, 0.25, 10);
  a.Observe(1.0, Report(true, 1.0));
  a.Observe(2.0, Report(true, 2.0));
  a.Observe(2.0, {false, std::nullopt, 2.0, 2.0});  // link lost: the last report said on
  EXPECT_TRUE(a.on());
  EXPECT_FALSE(a.known_off());
  a.Observe(2.2, {false, std::nullopt, 2.0, 2.0});
  EXPECT_TRUE(a.on());
  a.Observe(2.3, {false, std::nullopt, 2.0, 2.0});  // the lease (from 2.0) has run out
  EXPECT_FALSE(a.on());
  EXPECT_FALSE(a.known_off()) << "expired is not confirmed";
  ASSERT_EQ(a.spans().size(), 1u);
  EXPECT_DOUBLE_EQ(a.spans()[0].second, 2.25);
  // Back, with nothing reported yet on the new link: still unknown.
  a.Observe(3.0, {true, std::nullopt, 2.0, 2.0});
  EXPECT_FALSE(a.known_off());
  a.Observe(3.1, Report(false, 3.1));
  EXPECT_TRUE(a.known_off());
  // A link lost while off stays off.
  a.Observe(4.0, {false, std::nullopt, 3.1, 2.0});
  EXPECT_FALSE(a.on());
  a.Finish(5);
  EXPECT_DOUBLE_EQ(a.on_total_s(), 1.25);
}

// Issue 29: a host stopped for 3 s with the laser on (SIGSTOP) finds the report "off" when it
// runs again. The lease held the real laser to its last renewal + 250 ms; the account says so
// rather than counting the whole gap.
TEST(LaserAccount, AGapInTheEvidenceCountsNoLongerThanTheLease) {
  loop::LaserAccount a(0, 0.25, 10);
  a.Observe(1.0, Report(true, 1.0));
  a.Observe(1.01, Report(true, 1.01));  // the last tick before the host stopped
  a.Observe(4.0, Report(false, 4.0, 1.01));
  ASSERT_EQ(a.spans().size(), 1u);
  EXPECT_DOUBLE_EQ(a.spans()[0].first, 1.0);
  EXPECT_DOUBLE_EQ(a.spans()[0].second, 1.26);
  // The reports stop (a frozen controller) while the host renews until its watchdog gives up
  // at 5.5 s: on until the last renewal + lease, not while the stale report says on.
  a.Observe(5.0, Report(true, 5.0));
  for (double t = 5.0; t < 7.0; t += 0.005) a.Observe(t, {true, true, 5.0, std::min(t, 5.5)});
  EXPECT_FALSE(a.on());
  EXPECT_FALSE(a.known_off());
  ASSERT_EQ(a.spans().size(), 2u);
  EXPECT_NEAR(a.spans()[1].second, 5.75, 1e-9);
}

}  // namespace
}  // namespace lintel
