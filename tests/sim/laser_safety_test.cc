// The laser's safety in simulated time: the host's Controller and the simulated controller
// (which does exactly what the firmware must) joined by an in-memory serial line and stepped
// every 5 ms, as the runner ticks. Every bound is read from the simulated controller's own
// laser, on both sides: switched off after the limit and before limit + 100 ms.
#include <gtest/gtest.h>

#include "core/devices/controller.h"
#include "core/loop/laser_account.h"
#include "core/sim/controller_sim.h"
#include "core/sim/scene_json.h"
#include "core/sim/world.h"

namespace lintel::sim {
namespace {

// A serial line in memory; unplugging it fails the host's writes and reads.
class Wire : public devices::Transport {
 public:
  bool Write(std::span<const uint8_t> bytes) override {
    if (!open) return false;
    to_controller.insert(to_controller.end(), bytes.begin(), bytes.end());
    return true;
  }
  std::vector<uint8_t> Read(int) override {
    std::vector<uint8_t> out;
    out.swap(to_host);
    return out;
  }
  bool IsOpen() const override { return open; }
  std::string error() const override { return open ? "" : "unplugged"; }
  std::vector<uint8_t> to_controller, to_host;
  bool open = true;
};

class Rig {
 public:
  explicit Rig(const devices::SafetyLimits& limits = {})
      : world_(BuildWorld(*BuiltinScene("corridor"))), controller(world_, {}) {
    auto wire = std::make_unique<Wire>();
    wire_ = wire.get();
    host = std::make_unique<devices::Controller>(std::move(wire), limits);
  }
  // Advances `seconds` in 5 ms steps. The host ticks unless it is hung; the first time the
  // simulated laser lights and goes dark is recorded.
  void Run(double seconds, bool host_ticks = true) {
    for (const double end = now + seconds - 1e-9; now < end;) {
      now += 0.005;
      controller.Receive(wire_->to_controller, now);
      wire_->to_controller.clear();
      const std::vector<uint8_t> reports = controller.Advance(now);
      if (wire_->open) wire_->to_host.insert(wire_->to_host.end(), reports.begin(), reports.end());
      if (host_ticks) {
        host->Tick(now, 0);
        account.Observe(now, loop::LaserAccount::EvidenceOf(*host));
      }
      if (controller.laser_on() && lit_at < 0) lit_at = now;
      if (!controller.laser_on() && lit_at >= 0 && dark_at < 0) dark_at = now;
    }
  }
  // A "Laser 1" that the host never sent, arriving at the controller (forged, or a bit flip).
  void Forge(const protocol::Packet& p) {
    const auto b = protocol::Encode(p);
    controller.Receive(b, now);
  }
  Wire& wire() { return *wire_; }

  double now = 0, lit_at = -1, dark_at = -1;
  World world_;
  ControllerSim controller;
  std::unique_ptr<devices::Controller> host;
  loop::LaserAccount account{0, 0.25, 10};

 private:
  Wire* wire_ = nullptr;
};

TEST(LaserLease, TheControllerSwitchesItselfOffWhenRenewalsStop) {
  const World world = BuildWorld(*BuiltinScene("corridor"));
  ControllerSim c(world, {});
  const auto on = protocol::Encode(protocol::Laser(true));
  c.Receive(on, 0);
  double lit = -1, dark = -1;
  for (double t = 0.001; t < 1; t += 0.001) {
    c.Advance(t);
    if (c.laser_on() && lit < 0) lit = t;
    if (!c.laser_on() && lit >= 0 && dark < 0) dark = t;
  }
  EXPECT_NEAR(lit, ControllerSimParams().laser_delay_s, 0.002);
  const double lease = protocol::kLeaseDefaultMs / 1000.0;
  EXPECT_GT(dark, lease);  // measured from the one "on" packet
  EXPECT_LT(dark, lease + 0.1);
  EXPECT_EQ(c.lease_expiries(), 1);
}

TEST(LaserLease, RenewalsKeepItOnAndTheLeaseIsSetByTheHost) {
  const World world = BuildWorld(*BuiltinScene("corridor"));
  ControllerSim c(world, {});
  c.Receive(protocol::Encode(protocol::LaserLease(100)), 0);
  const std::vector<uint8_t> reply = c.Advance(0.001);
  ASSERT_GE(reply.size(), 4u);
  EXPECT_EQ(reply[1], uint8_t(protocol::PacketType::kLaserLease));
  EXPECT_DOUBLE_EQ(c.lease_s(), 0.1);
  // Renewed every 90 ms (inside 100 ms): on throughout.
  for (double t = 0.01; t < 1.0; t += 0.09) {
    c.Receive(protocol::Encode(protocol::Laser(true)), t);
    for (double u = t; u < t + 0.09; u += 0.005) c.Advance(u);
    if (t > 0.05) {
      EXPECT_TRUE(c.laser_on()) << t;
    }
  }
  // A renewal 10 ms too late: it has gone off, and stays off until the next "on".
  for (double u = 1.0; u < 1.2; u += 0.005) c.Advance(u);
  EXPECT_FALSE(c.laser_on());
  // An out-of-range lease is refused (the reply says which one is in force).
  c.Receive(protocol::Encode({uint8_t(protocol::PacketType::kLaserLease), 10}), 1.3);
  EXPECT_DOUBLE_EQ(c.lease_s(), 0.1);
}

TEST(LaserLease, TheHostRenewsTheLeaseWhileItHoldsTheLaserOn) {
  Rig rig;
  rig.Run(0.1);
  EXPECT_EQ(rig.host->state().lease_ms, std::optional<int>(250));  // the controller's reply
  rig.host->SetLaser(true, rig.now);
  rig.Run(1.5);
  EXPECT_TRUE(rig.controller.laser_on());
  EXPECT_EQ(rig.controller.lease_expiries(), 0);
  EXPECT_EQ(rig.host->state().uncommanded_laser, 0u);
}

TEST(LaserLease, AHungHostLosesTheLaserWithinTheLease) {
  Rig rig;
  rig.Run(0.1);
  rig.host->SetLaser(true, rig.now);
  const double on_cmd = rig.now;
  rig.Run(0.2);
  ASSERT_TRUE(rig.controller.laser_on());
  rig.Run(1.0, /*host_ticks=*/false);              // the host process stops: no more renewals
  const double last_renewal_bound = on_cmd + 0.2;  // it renewed at most until then
  ASSERT_GE(rig.dark_at, 0);
  EXPECT_LT(rig.dark_at, last_renewal_bound + 0.25 + 0.1);
  EXPECT_GT(rig.dark_at, on_cmd + 0.2);  // not before the host stopped
}

TEST(LaserInterlock, TheOnTimeLimitIsBoundedOnBothSides) {
  for (const double limit : {0.3, 0.5, 1.2}) {
    devices::SafetyLimits limits;
    limits.laser_max_on_s = limit;
    Rig rig(limits);
    rig.Run(0.1);
    const double commanded = rig.now;
    rig.host->SetLaser(true, commanded);
    rig.Run(limit + 1.0);  // nobody says off
    ASSERT_GE(rig.dark_at, 0) << limit;
    EXPECT_GE(rig.dark_at - commanded, limit) << limit;
    EXPECT_LT(rig.dark_at - commanded, limit + 0.1) << limit;
    EXPECT_FALSE(rig.host->laser_commanded());
  }
}

TEST(LaserInterlock, AForgedLaserOnIsSwitchedOffCountedAndLogged) {
  Rig rig;
  rig.Run(1.0);
  const double forged = rig.now;
  rig.Forge(protocol::Laser(true));  // 81 05 00 01, never sent by the host
  rig.Run(1.0);
  ASSERT_GE(rig.lit_at, 0) << "the forged packet did light the laser";
  ASSERT_GE(rig.dark_at, 0);
  // Off within the lease + 100 ms, measured at the controller; in fact the host's check of
  // the reports is faster than the lease.
  EXPECT_LT(rig.dark_at - forged, 0.25 + 0.1);
  EXPECT_LT(rig.dark_at - forged, 0.15);
  EXPECT_EQ(rig.host->state().uncommanded_laser, 1u);
  bool logged = false;
  for (const auto& e : rig.host->log())
    logged |= e.problem && e.text.find("without a command") != std::string::npos;
  EXPECT_TRUE(logged);
  EXPECT_GT(rig.account.on_total_s(), 0.0) << "the stray light counts towards the duty cycle";
  EXPECT_GT(rig.account.duty_max(), 0.0);
}

TEST(LaserInterlock, UnpluggingTurnsTheControllersLaserOffAndPacketsForADeadLinkAreNotLogged) {
  Rig rig;
  rig.Run(0.1);
  rig.host->SetLaser(true, rig.now);
  rig.Run(0.3);
  ASSERT_TRUE(rig.controller.laser_on());
  const size_t logged = rig.host->log_serial();
  rig.wire().open = false;
  rig.controller.HostGone(rig.now);  // the controller sees its USB host go
  EXPECT_FALSE(rig.controller.laser_on());
  const double down = rig.now;
  rig.Run(1.0);
  rig.host->SetLaser(false, rig.now);
  size_t sent_after = 0;
  for (const auto& e : rig.host->log())
    if (e.sent && e.time_s > down) ++sent_after;
  EXPECT_EQ(sent_after, 0u) << "nothing reached the controller, so nothing is logged as sent";
  EXPECT_GE(rig.host->log_serial(), logged);
  // The host's account cannot see the laser: it counts it on until the lease ran out, one
  // lease after the last thing that renewed it (its last report or the host's last renewal
  // before the cable went).
  EXPECT_FALSE(rig.account.known_off());
  ASSERT_FALSE(rig.account.spans().empty());
  const double renewed = std::max(rig.host->state().laser_reported_s, rig.host->last_renewal_s());
  EXPECT_LE(renewed, down + 1e-9);
  EXPECT_GT(renewed, down - 0.25 / 3 - 0.01);  // renewed every third of a lease until then
  EXPECT_NEAR(rig.account.spans().back().second, renewed + 0.25, 1e-9);
}

}  // namespace
}  // namespace lintel::sim
