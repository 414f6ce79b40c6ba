// The closed loop's scorer (core/loop/loop_score.h) on hand-made ground truth, and the laser
// account (core/loop/laser_account.h) on hand-made reports: the arithmetic the loop's
// figures and safety summary rest on.
#include "core/loop/loop_score.h"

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

TEST(LaserAccount, ShortRunsAreDividedByTheWindowNotShownAsZero) {
  loop::LaserAccount a(0, 0.25, 10);
  a.Observe(0.0, true, false);
  a.Observe(1.0, true, true);
  a.Observe(1.5, true, false);
  a.Finish(3.0);
  EXPECT_DOUBLE_EQ(a.on_total_s(), 0.5);
  EXPECT_DOUBLE_EQ(a.longest_on_s(), 0.5);
  EXPECT_DOUBLE_EQ(a.duty_max(), 0.05);  // 0.5 s in any 10 s window holding the 3 s run
  EXPECT_TRUE(a.known_off());
}

TEST(LaserAccount, TheWorstWindowIsFound) {
  loop::LaserAccount a(0, 0.25, 10);
  // 1 s on every 5 s, then 4 s on at 20 s: the worst window holds 4 s and one 1 s pulse.
  for (int k = 0; k < 4; ++k) {
    a.Observe(5.0 * k, true, true);
    a.Observe(5.0 * k + 1, true, false);
  }
  a.Observe(20, true, true);
  a.Observe(24, true, false);
  a.Finish(30);
  EXPECT_DOUBLE_EQ(a.on_total_s(), 8.0);
  EXPECT_DOUBLE_EQ(a.longest_on_s(), 4.0);
  EXPECT_NEAR(a.duty_max(), 0.5, 1e-9);  // [15, 25): 1 s + 4 s
}

TEST(LaserAccount, ALinkDownCountsTheLaserOnUntilTheLeaseRunsOut) {
  loop::LaserAccount a(0, 0.25, 10);
  a.Observe(1.0, true, true);
  a.Observe(2.0, false, true);  // link lost: the last report said on
  EXPECT_TRUE(a.on());
  EXPECT_FALSE(a.known_off());
  a.Observe(2.2, false, true);
  EXPECT_TRUE(a.on());
  a.Observe(2.3, false, true);  // the lease (from 2.0) has run out
  EXPECT_FALSE(a.on());
  EXPECT_FALSE(a.known_off()) << "expired is not confirmed";
  ASSERT_EQ(a.spans().size(), 1u);
  EXPECT_DOUBLE_EQ(a.spans()[0].second, 2.25);
  // Back, with nothing reported yet on the new link: still unknown.
  a.Observe(3.0, true, std::nullopt);
  EXPECT_FALSE(a.known_off());
  a.Observe(3.1, true, false);
  EXPECT_TRUE(a.known_off());
  // A link lost while off stays off.
  a.Observe(4.0, false, false);
  EXPECT_FALSE(a.on());
  a.Finish(5);
  EXPECT_DOUBLE_EQ(a.on_total_s(), 1.25);
}

}  // namespace
}  // namespace lintel
