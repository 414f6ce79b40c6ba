// The loop under faults, in simulated time with the simulated controller (tests/support/
// sim_time_rig.h): what the laser did is read from the simulated controller's own light, not
// from what the host believes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>

#include "core/protocol/controller_protocol.h"
#include "tests/support/sim_time_rig.h"

namespace lintel::loop {
namespace {

using testing::FrameCache;
using testing::SimTimeRig;

std::vector<uint8_t> Bytes(const protocol::Packet& p) {
  const auto b = protocol::Encode(p);
  return {b.begin(), b.end()};
}

// The longest the host itself holds the laser on for one pair, plus one lease: the most any
// light may last, whatever the fault (the "about 0.5 s").
double LitBound(const DetectorParams& p, const devices::SafetyLimits& l) {
  return p.loop.verify_timeout_ms / 1000 + l.laser_lease_s + 0.01;  // + two ticks of slack
}

struct Turn {
  double from_s = 0, to_s = 0;  // the pan command to the steady frame
};

// The first centring turn of a run of `scene` that comes after a pair was measured (the loop
// then holds what that pair left: the defect of issue 29 lived there).
std::optional<Turn> FirstTurnAfterAPair(const std::string& scene, FrameCache* cache) {
  SimTimeRig rig(scene, {}, {}, cache);
  std::optional<Turn> turn;
  bool measured = false;
  while (!rig.done() && rig.now() - rig.start() < 10) {
    const size_t seen = rig.events().size();
    rig.Tick();
    for (size_t i = seen; i < rig.events().size(); ++i) {
      const LoopEvent& e = rig.events()[i];
      if (const auto* v = e.As<VerifyEvent>()) measured |= v->end == VerifyEnd::kMeasured;
      if (const auto* s = e.As<StateEvent>(); s && s->centre_pan && !turn && measured)
        turn = Turn{e.time_s, 0};
      if (e.As<AimedEvent>() && turn && turn->to_s == 0) {
        turn->to_s = e.time_s;
        return turn;
      }
    }
  }
  return std::nullopt;
}

// Issue 29, item 1: one stray "laser on" at any moment of a centring turn. For each tick of
// the turn, a run with the stray at that tick: the light ends within one pair and one lease
// of it (never the 2 s interlock), the duty cycle stays within its limit, the fault is logged,
// and the loop is back in Search and measuring a pair again within 2 s.
void StrayAtEveryTickOfATurn(bool towards_host) {
  FrameCache cache;
  const auto turn = FirstTurnAfterAPair("corridor", &cache);
  ASSERT_TRUE(turn) << "the corridor has a doorway centred after a pair";
  ASSERT_GT(turn->to_s - turn->from_s, 0.1);
  const DetectorParams params;
  const devices::SafetyLimits limits;
  int runs = 0;
  // Every tick from the pan command to the last before the steady frame, when the laser goes
  // on for the pair (a forged command lights the laser after the driver's delay: one that
  // would light it after the loop's own "on" is no stray).
  const double end =
      turn->to_s - (towards_host ? 0 : sim::ControllerSimParams().laser_delay_s) - 1e-9;
  for (double at = turn->from_s; at < end; at += SimTimeRig::kTickS, ++runs) {
    SimTimeRig rig("corridor", params, limits, &cache);
    while (rig.now() < at - 1e-9) rig.Tick();
    const size_t before = rig.events().size();
    // An "on" that reaches the host just after its own "off" may be the controller's state
    // before the off arrived: within that grace it is not called a fault (the lease still
    // bounds it, and the bounds below hold).
    double last_off = -1e9;
    for (const auto& e : rig.controller().log())
      if (e.sent && e.packet.type == uint8_t(protocol::PacketType::kLaser) && !e.packet.payload)
        last_off = e.time_s;
    const bool in_grace = at - last_off <= devices::Controller::kReportGraceS + 0.005;
    if (towards_host)
      rig.InjectTowardsHost(Bytes(protocol::Laser(true)));  // a stray report
    else
      rig.InjectTowardsController(Bytes(protocol::Laser(true)));  // a forged command
    rig.Run(3.0);
    const std::string where = "stray at " + std::to_string(at - rig.start()) + " s";
    EXPECT_LE(rig.LongestLitS(), LitBound(params, limits)) << where;
    // Not lit through the half second after the stray: whatever it lit went off.
    bool dark_after = false;
    for (double t = at; t < at + 0.5 && !dark_after; t += SimTimeRig::kTickS) {
      bool lit = false;
      for (const auto& [on, off] : rig.LitSpans()) lit |= on <= t && t < off;
      dark_after |= !lit;
    }
    EXPECT_TRUE(dark_after) << where;
    EXPECT_LE(rig.LitDutyMax(params.loop.duty_window_s), params.loop.laser_duty_max) << where;
    EXPECT_LE(rig.host().laser().duty_max(), params.loop.laser_duty_max) << where;
    bool fault = false;
    std::optional<double> searching, measured;
    for (size_t i = before; i < rig.events().size(); ++i) {
      const LoopEvent& e = rig.events()[i];
      if (const auto* f = e.As<FaultEvent>()) fault |= f->kind == FaultKind::kLaserUncommanded;
      if (const auto* s = e.As<StateEvent>(); s && s->to == LoopState::kSearch && !searching)
        searching = e.time_s;
      if (const auto* v = e.As<VerifyEvent>(); v && v->end == VerifyEnd::kMeasured && !measured)
        measured = e.time_s;
    }
    if (!in_grace) {
      EXPECT_TRUE(fault) << where;
    }
    ASSERT_TRUE(searching) << where << ": never back in Search";
    EXPECT_LT(*searching - at, 2.0) << where;
    ASSERT_TRUE(measured) << where << ": no pair measured after it";
    EXPECT_LT(*measured - at, 2.0) << where;
    EXPECT_LT(rig.LongestBlindS(), 2.0) << where;
    EXPECT_TRUE(rig.Finish()) << where;
  }
  std::printf("%d runs, one per tick of a %.0f ms turn\n", runs,
              1000 * (turn->to_s - turn->from_s));
  EXPECT_GT(runs, 20);
}

TEST(StrayLaser, AReportTowardsTheHostDuringACentringTurn) { StrayAtEveryTickOfATurn(true); }
TEST(StrayLaser, AForgedCommandAtTheControllerDuringACentringTurn) {
  StrayAtEveryTickOfATurn(false);
}

// Issue 29, item 3: the controller's firmware stops for 3 s (a frozen process here) while its
// laser is lit for a pair. Its watchdog resets it: the light ends within watchdog_s of the
// stop, although no code ran. The host, which cannot know that, never reports the laser as
// known off while the controller is silent, and counts no more than its renewals plus one
// lease. A host stopped 3 s with the laser on counts one lease, not the 3 s.
TEST(FrozenDevices, AControllerFrozenWithTheLaserOnIsDarkByItsWatchdog) {
  SimTimeRig rig("corridor");
  while (!rig.controller_sim().LaserLit(rig.now()) && rig.now() - rig.start() < 10) rig.Tick();
  ASSERT_TRUE(rig.controller_sim().LaserLit(rig.now())) << "a pair lit the laser";
  const double frozen = rig.now();
  rig.FreezeControllerUntil(frozen + 3);
  bool claimed_off = false;
  for (int i = 0; i < 3 / SimTimeRig::kTickS; ++i) {
    rig.Tick();
    claimed_off |= rig.host().laser().known_off();
  }
  const auto spans = rig.LitSpans();
  ASSERT_FALSE(spans.empty());
  EXPECT_LE(spans.back().second, frozen + sim::ControllerSimParams().watchdog_s + 1e-9);
  EXPECT_FALSE(claimed_off) << "a silent controller cannot say its laser is off";
  const DetectorParams params;
  const devices::SafetyLimits limits;
  // The host renews until its own watchdog (loop.controller_timeout_ms) has made the loop
  // safe, and counts the light until one lease after that.
  EXPECT_LT(rig.host().laser().longest_on_s(),
            params.loop.controller_timeout_ms / 1000 + limits.laser_lease_s + 0.05);
  EXPECT_LE(rig.host().laser().duty_max(), params.loop.laser_duty_max);
  rig.Run(1.0);
  EXPECT_TRUE(rig.Finish()) << "back, the controller confirms the laser off";
  EXPECT_GE(rig.controller_sim().watchdog_resets(), 1);
}

TEST(FrozenDevices, AHostStoppedWithTheLaserOnCountsOneLeaseNotTheGap) {
  SimTimeRig rig("corridor");
  while (!rig.controller_sim().LaserLit(rig.now()) && rig.now() - rig.start() < 10) rig.Tick();
  ASSERT_TRUE(rig.controller_sim().LaserLit(rig.now()));
  const double stopped = rig.now();
  rig.FreezeHostUntil(stopped + 3);
  rig.Run(4.0);
  const devices::SafetyLimits limits;
  // The controller's lease switched it off one lease after the host's last renewal; the host,
  // when it runs again, counts exactly that.
  EXPECT_LE(rig.LongestLitS(), LitBound({}, limits));
  EXPECT_LT(rig.host().laser().longest_on_s(), limits.laser_lease_s + 0.1);
  EXPECT_TRUE(rig.Finish());
}

// Issue 29's sweep: a fault of each kind at each of 50 moments of a run of the built-in
// corridor. For every one: no light lasts longer than the host's own longest pair plus one
// lease, the duty cycle never passes its limit (as lit, and as the host counts it), the loop
// is never blind for 2 s while frames arrive, and it ends with the laser off and confirmed.
struct FaultKindCase {
  const char* name;
  std::function<void(SimTimeRig&)> begin, end;  // at the moment, and 1 s later
};

std::vector<FaultKindCase> Faults() {
  const auto on = Bytes(protocol::Laser(true));
  const auto lease = Bytes({uint8_t(protocol::PacketType::kLaserLease), 2000});
  const std::vector<uint8_t> noise = {0x00, 0xFF, 0x81, 0x99, 0x13, 0x81, 0x05, 0x00, 0x07, 0x42};
  return {
      {"unplug", [](SimTimeRig& r) { r.Unplug(); }, [](SimTimeRig& r) { r.Replug(); }},
      {"stall", [](SimTimeRig& r) { r.StallCameraUntil(r.now() + 1.2); }, nullptr},
      {"noise", [=](SimTimeRig& r) { r.InjectTowardsHost(noise); }, nullptr},
      {"noise_to_controller", [=](SimTimeRig& r) { r.InjectTowardsController(noise); }, nullptr},
      {"laser_dead", [](SimTimeRig& r) { r.SetLaserDead(true); },
       [](SimTimeRig& r) { r.SetLaserDead(false); }},
      {"laser_forge", [=](SimTimeRig& r) { r.InjectTowardsController(on); }, nullptr},
      {"laser_report", [=](SimTimeRig& r) { r.InjectTowardsHost(on); }, nullptr},
      {"lease_forge", [=](SimTimeRig& r) { r.InjectTowardsController(lease); }, nullptr},
      {"lease_report", [=](SimTimeRig& r) { r.InjectTowardsHost(lease); }, nullptr},
      {"host_frozen", [](SimTimeRig& r) { r.FreezeHostUntil(r.now() + 1.0); }, nullptr},
      {"controller_frozen", [](SimTimeRig& r) { r.FreezeControllerUntil(r.now() + 1.0); }, nullptr},
  };
}

class FaultSweep : public ::testing::TestWithParam<size_t> {};

TEST_P(FaultSweep, AtFiftyMomentsOfTheCorridor) {
  const FaultKindCase fault = Faults()[GetParam()];
  const DetectorParams params;
  const devices::SafetyLimits limits;
  FrameCache cache;
  double worst_lit = 0, worst_blind = 0;
  // Latest first: its run, until its fault, renders the frames every earlier one then finds.
  for (int k = 49; k >= 0; --k) {
    const double at = 1.0 + 0.3 * k + 0.0017 * (k % 7);  // not always in step with the reports
    SimTimeRig rig("corridor", params, limits, &cache);
    rig.Run(at);
    fault.begin(rig);
    rig.Run(1.0);
    if (fault.end) fault.end(rig);
    rig.Run(2.5);
    const std::string where = std::string(fault.name) + " at " + std::to_string(at) + " s";
    EXPECT_LE(rig.LongestLitS(), LitBound(params, limits)) << where;
    EXPECT_LE(rig.LitDutyMax(params.loop.duty_window_s), params.loop.laser_duty_max) << where;
    EXPECT_LE(rig.host().laser().duty_max(), params.loop.laser_duty_max) << where;
    EXPECT_LT(rig.LongestBlindS(), 2.0) << where;
    EXPECT_GT(rig.host().machine().frames_searched(), 0) << where;
    EXPECT_TRUE(rig.Finish()) << where << ": the laser not confirmed off at the end";
    EXPECT_EQ(rig.Score().trap_announcements + rig.Score().false_announcements, 0) << where;
    worst_lit = std::max(worst_lit, rig.LongestLitS());
    worst_blind = std::max(worst_blind, rig.LongestBlindS());
  }
  std::printf("%s: longest light %.3f s (bound %.3f), longest blind %.2f s\n", fault.name,
              worst_lit, LitBound(params, limits), worst_blind);
}

INSTANTIATE_TEST_SUITE_P(EachKind, FaultSweep, ::testing::Range<size_t>(0, Faults().size()),
                         [](const ::testing::TestParamInfo<size_t>& i) {
                           return std::string(Faults()[i.param].name);
                         });

}  // namespace
}  // namespace lintel::loop
