// The laser pair taker with time driven by the test: a camera at 30 fps and a controller that
// reports the laser 40 ms after each command (or never).
#include "core/rig/pair_taker.h"

#include <gtest/gtest.h>

namespace lintel::loop {
namespace {

struct Rig {
  double now = 0, last_frame = -1;
  int index = 0;
  bool commanded = false, link = true, dead = false;
  double switched_at = -1;  // the controller reports the new state from then
  bool reported = false;
  std::vector<PairTick> ticks;

  PairTick Step(PairTaker& t) {
    now += 0.005;
    if (!dead && switched_at >= 0 && now >= switched_at) {
      reported = commanded;
      switched_at = -1;
    }
    std::optional<CameraFrame> frame;
    if (now - last_frame >= 1.0 / 30) {
      last_frame = now;
      frame = CameraFrame{now, index++, {}};
    }
    DeviceView v;
    v.controller_ok = link;
    v.laser_on = reported;
    v.last_report_s = now;
    PairTick tick = t.Step(now, frame, v);
    if (tick.laser && *tick.laser != commanded) {
      commanded = *tick.laser;
      switched_at = now + 0.040;
    }
    ticks.push_back(tick);
    return tick;
  }
};

TEST(PairTaker, TakesACleanOffFrameThenTheFirstSettledOnFrameAndSwitchesOffAtOnce) {
  PairTakerOptions o;
  o.settle_ms = 10;
  PairTaker t(o);
  Rig rig;
  t.Request(2);
  std::vector<LaserPair> pairs;
  for (int i = 0; i < 400 && t.busy(); ++i) {
    const bool reported_on = rig.reported;
    const PairTick tick = rig.Step(t);
    if (tick.pair) {
      pairs.push_back(*tick.pair);
      EXPECT_EQ(tick.laser, std::optional<bool>(false));  // off in the same step
      EXPECT_TRUE(reported_on);
    }
    EXPECT_TRUE(tick.failure.empty()) << tick.failure;
  }
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_FALSE(t.busy());
  EXPECT_FALSE(t.laser_commanded());
  for (const LaserPair& p : pairs) {
    EXPECT_LT(p.off.index, p.on.index);
    // The on exposure started settle_ms after the controller's report (40 ms after the command).
    EXPECT_GE(p.laser_on_ms, 40.0);
    EXPECT_LT(p.laser_on_ms, 40.0 + 10 + 1000.0 / 30 + 10);
  }
  // The second pair's off frame started after the first pair's laser was reported off.
  EXPECT_GE(pairs[1].off.time_s, pairs[0].on.time_s + 0.040);
  EXPECT_EQ(pairs[1].serial, 2);
}

TEST(PairTaker, AControllerThatNeverConfirmsEndsTheRequestWithTheLaserOff) {
  PairTakerOptions o;
  o.confirm_timeout_ms = 300;
  PairTaker t(o);
  Rig rig;
  rig.dead = true;
  t.Request(3);
  std::string failure;
  double on_at = -1, failed_at = -1;
  for (int i = 0; i < 400 && t.busy(); ++i) {
    const PairTick tick = rig.Step(t);
    if (tick.laser == std::optional<bool>(true)) on_at = rig.now;
    if (!tick.failure.empty()) {
      failure = tick.failure;
      failed_at = rig.now;
      EXPECT_EQ(tick.laser, std::optional<bool>(false));
    }
    EXPECT_FALSE(tick.pair);
  }
  EXPECT_NE(failure.find("did not confirm the laser on within 300 ms"), std::string::npos)
      << failure;
  EXPECT_NEAR(failed_at - on_at, 0.300, 0.006);
  EXPECT_FALSE(t.laser_commanded());
  EXPECT_FALSE(t.busy());
}

TEST(PairTaker, ALinkLostMidPairSwitchesTheLaserOff) {
  PairTaker t(PairTakerOptions{});
  Rig rig;
  t.Request(1);
  for (int i = 0; i < 400 && !t.laser_commanded(); ++i) rig.Step(t);
  ASSERT_TRUE(t.laser_commanded());
  rig.link = false;
  const PairTick tick = rig.Step(t);
  EXPECT_EQ(tick.laser, std::optional<bool>(false));
  EXPECT_NE(tick.failure.find("link is down"), std::string::npos);
  EXPECT_FALSE(t.busy());
}

TEST(PairTaker, ContinuousPairsKeepTheLaserWithinItsDutyCycle) {
  PairTakerOptions o;
  o.duty_max = 0.2;
  o.duty_window_s = 10;
  PairTaker t(o);
  Rig rig;
  t.Request(0);
  double max_duty = 0;
  bool waited = false;
  for (int i = 0; i < 12000; ++i) {  // 60 s
    rig.Step(t);
    max_duty = std::max(max_duty, t.Duty(rig.now));
    waited = waited || t.duty_waiting();
  }
  EXPECT_TRUE(waited);
  EXPECT_LE(max_duty, 0.2);
  // A pair waits until the window has room for its longest (600 ms): about 1.4 s of light per
  // 10 s, at 70-90 ms a pair.
  EXPECT_GT(t.pairs_taken(), 60);
  const PairTick stop = t.Stop(rig.now);
  EXPECT_EQ(stop.laser, std::optional<bool>(false));
  EXPECT_FALSE(t.busy());
}

}  // namespace
}  // namespace lintel::loop
