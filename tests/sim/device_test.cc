// The simulated controller and glove over real pseudo-terminals, as the app will use them.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>

#include "core/protocol/glove_protocol.h"
#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"
#include "core/sources/sim_source.h"
#include "tests/support/temp_dir.h"

namespace lintel::sim {
namespace {

namespace fs = std::filesystem;
using protocol::Packet;
using Clock = std::chrono::steady_clock;

// One end of a serial line, opened like the app opens /dev/ttyACM0.
class Port {
 public:
  // `glove`: frame 4-byte packets without the controller's type check.
  explicit Port(const std::string& path, bool glove = false) : glove_(glove) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ >= 0) {
      termios t{};
      ::tcgetattr(fd_, &t);
      ::cfmakeraw(&t);
      ::tcsetattr(fd_, TCSANOW, &t);
      ::tcflush(fd_, TCIFLUSH);
    }
  }
  ~Port() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  void Send(const std::vector<uint8_t>& bytes) {
    ASSERT_EQ(::write(fd_, bytes.data(), bytes.size()), ssize_t(bytes.size()));
  }
  void Send(const Packet& p) {
    const auto b = protocol::Encode(p);
    Send(std::vector<uint8_t>(b.begin(), b.end()));
  }
  // Reads packets until `want` accepts one or the deadline passes; the wait is poll(), so
  // the test is as fast as the device and fails only if the answer never comes.
  template <typename F>
  std::optional<Packet> WaitFor(F want, std::chrono::milliseconds deadline) {
    const auto end = Clock::now() + deadline;
    std::vector<protocol::StreamParser::Event> events;
    while (Clock::now() < end) {
      for (const auto& e : events)
        if (e.kind == protocol::StreamParser::Event::Kind::kPacket && want(e.packet))
          return e.packet;
      events.clear();
      pollfd p{fd_, POLLIN, 0};
      const int ms =
          int(std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count());
      if (::poll(&p, 1, std::max(ms, 0)) <= 0) break;
      uint8_t buf[256];
      const ssize_t n = ::read(fd_, buf, sizeof(buf));
      if (n <= 0) continue;
      if (!glove_) {
        parser_.Feed({buf, size_t(n)}, &events);
        continue;
      }
      for (ssize_t i = 0; i < n; ++i) {
        if (frame_.empty() && buf[i] != protocol::kHeader) continue;
        frame_.push_back(buf[i]);
        if (frame_.size() < 4) continue;
        protocol::StreamParser::Event e;
        e.packet = {frame_[1], uint16_t((frame_[2] << 8) | frame_[3])};
        events.push_back(e);
        frame_.clear();
      }
    }
    for (const auto& e : events)
      if (e.kind == protocol::StreamParser::Event::Kind::kPacket && want(e.packet)) return e.packet;
    return std::nullopt;
  }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  bool glove_ = false;
  std::vector<uint8_t> frame_;
  protocol::StreamParser parser_;
};

class DeviceServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("dev");
    dir_ = tmp_->path() / "link";  // made by the server
    std::string error;
    server_ = DeviceServer::Start({dir_.string(), *BuiltinScene("corridor"), {}, ""}, &error);
    ASSERT_TRUE(server_) << error;
  }
  void TearDown() override {
    server_.reset();
    tmp_.reset();
  }
  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
  std::unique_ptr<DeviceServer> server_;
};

TEST_F(DeviceServerTest, CreatesStableSymlinksToPseudoTerminals) {
  EXPECT_TRUE(fs::is_symlink(server_->controller_path()));
  EXPECT_EQ(fs::read_symlink(server_->controller_path()).string(), server_->controller_pty());
  EXPECT_EQ(server_->controller_pty().rfind("/dev/pts/", 0), 0u);
  EXPECT_TRUE(fs::is_symlink(server_->glove_path()));
  const std::string link = server_->controller_path();
  server_.reset();
  EXPECT_FALSE(fs::exists(fs::symlink_status(link)));
}

TEST_F(DeviceServerTest, LaserAnswersAfterItsSwitchingDelayAndNotBefore) {
  Port port(server_->controller_path());
  ASSERT_TRUE(port.ok());
  const auto sent = Clock::now();
  port.Send(protocol::Laser(true));
  const auto on = port.WaitFor([](const Packet& p) { return p == protocol::Laser(true); },
                               std::chrono::milliseconds(2000));
  const double elapsed = std::chrono::duration<double>(Clock::now() - sent).count();
  ASSERT_TRUE(on) << "no laser report";
  EXPECT_GE(elapsed, ControllerSimParams().laser_delay_s);  // modelled delay: 30 ms
  std::printf("laser on reported after %.1f ms (modelled delay 30 ms)\n", elapsed * 1000);
  EXPECT_TRUE(server_->Rig().laser_on);
  port.Send(protocol::Laser(false));
  EXPECT_TRUE(port.WaitFor([](const Packet& p) { return p == protocol::Laser(false); },
                           std::chrono::milliseconds(2000)));
}

TEST_F(DeviceServerTest, PanSlewsAtItsRateAndDrivesTheSimulatedCamera) {
  Port port(server_->controller_path());
  ASSERT_TRUE(port.ok());
  const auto sent = Clock::now();
  port.Send(protocol::PanFixed(200));  // 20 degrees left
  int last = 180, reports = 0;
  const auto reached = port.WaitFor(
      [&](const Packet& p) {
        if (p.type != uint8_t(protocol::PacketType::kPanFixed)) return false;
        EXPECT_GE(p.payload, last);  // moves one way, no overshoot
        last = p.payload;
        ++reports;
        return p.payload == 200;
      },
      std::chrono::milliseconds(3000));
  ASSERT_TRUE(reached);
  const double elapsed = std::chrono::duration<double>(Clock::now() - sent).count();
  EXPECT_GE(elapsed, 20.0 / ControllerSimParams().slew_deg_s - 0.06);  // one report period
  EXPECT_GE(reports, 3);
  // The camera now looks 20 degrees to the left.
  std::string error;
  SourceOptions options;
  options.sim_link = dir_.string();
  auto linked = OpenSimSource("sim:corridor", options, &error);
  ASSERT_TRUE(linked) << error;
  auto fixed = OpenSimSource("sim:corridor", {}, &error);
  FrameTruth truth;
  const cv::Mat panned = linked->RenderFrame(10, false, &truth);
  EXPECT_DOUBLE_EQ(truth.rig.pan_deg, 20.0);
  EXPECT_GT(cv::norm(panned, fixed->RenderFrame(10, false, nullptr), cv::NORM_L1), 1e6);
  // Commands beyond the mechanical limit stop at it.
  port.Send(protocol::PanFixed(360));
  EXPECT_TRUE(port.WaitFor([](const Packet& p) { return p == protocol::PanFixed(270); },
                           std::chrono::milliseconds(5000)));
}

TEST_F(DeviceServerTest, SonarsSeeTheWallsAndGarbageIsSkipped) {
  Port port(server_->controller_path());
  ASSERT_TRUE(port.ok());
  // Sonar 3 points 80 degrees left; the chair is on the axis of a 2.2 m corridor.
  const auto sonar =
      port.WaitFor([](const Packet& p) { return p.type == 9; }, std::chrono::milliseconds(2000));
  ASSERT_TRUE(sonar);
  EXPECT_NEAR(sonar->payload, 110, 5);
  port.Send(std::vector<uint8_t>{0x00, 0xFF, 0x42, 0x81, 0x77});  // noise, a bad type
  port.Send(protocol::TiltFixed(100));
  EXPECT_TRUE(port.WaitFor([](const Packet& p) { return p == protocol::TiltFixed(100); },
                           std::chrono::milliseconds(3000)));
  EXPECT_GE(server_->garbage_bytes(), 3u);
}

TEST_F(DeviceServerTest, GloveRecordsPatternsAndAcknowledges) {
  Port glove(server_->glove_path(), true);
  ASSERT_TRUE(glove.ok());
  protocol::GlovePattern p;
  protocol::GloveFrame f;
  f.intensity[3] = 200;
  f.duration_ms = 120;
  p.frames = {f};
  p.repeats = 2;
  glove.Send(protocol::PatternBytes(p));
  const auto ack = glove.WaitFor([](const Packet& k) { return k.type == 0x2C; },
                                 std::chrono::milliseconds(2000));
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->payload, 1);
  const auto patterns = server_->Patterns();
  ASSERT_EQ(patterns.size(), 1u);
  EXPECT_EQ(patterns[0].pattern, p);
}

TEST_F(DeviceServerTest, UnplugRemovesThePortAndReplugRestoresIt) {
  {
    Port port(server_->controller_path());
    ASSERT_TRUE(port.ok());
    server_->Unplug();
    EXPECT_FALSE(fs::exists(fs::symlink_status(server_->controller_path())));
    pollfd p{port.fd(), POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 2000), 1);
    EXPECT_TRUE(p.revents & (POLLHUP | POLLERR)) << p.revents;  // the host sees the unplug
  }
  std::string error;
  ASSERT_TRUE(server_->Replug(&error)) << error;
  Port again(server_->controller_path());
  ASSERT_TRUE(again.ok());
  again.Send(protocol::Laser(true));
  EXPECT_TRUE(again.WaitFor([](const Packet& k) { return k == protocol::Laser(true); },
                            std::chrono::milliseconds(2000)));
}

}  // namespace
}  // namespace lintel::sim

// The host side's safety interlocks (core/devices/controller.h) against the simulated
// controller over the same pseudo-terminal.
#include "core/devices/controller.h"
#include "core/devices/glove.h"
#include "core/devices/glove_patterns.h"

namespace lintel::sim {
namespace {

double Seconds() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

// Ticks until `done` holds or the deadline passes (each Tick waits on the tty, no sleeps).
template <typename F>
bool TickUntil(devices::Controller& c, F done, double deadline_s) {
  const double end = Seconds() + deadline_s;
  while (Seconds() < end) {
    c.Tick(Seconds(), 10);
    if (done()) return true;
  }
  return false;
}

// The lease the controller holds must be the host's (issue 29, item 2): over the pty, with
// the host's real Controller against the simulated controller.
TEST_F(DeviceServerTest, TheLaserStaysOffUntilTheControllerConfirmsTheHostsLease) {
  std::string error;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {}, Seconds());
  ASSERT_TRUE(c.link_ok()) << error;
  EXPECT_FALSE(c.lease_confirmed());
  c.SetLaser(true, Seconds());  // before the reply: refused, and said why
  EXPECT_FALSE(c.laser_commanded());
  EXPECT_NE(c.last_error().find("not confirmed the laser lease"), std::string::npos);
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.lease_confirmed(); }, 3));
  c.SetLaser(true, Seconds());
  EXPECT_TRUE(c.laser_commanded());
  c.SetLaser(false, Seconds());
}

TEST_F(DeviceServerTest, AForgedLeaseIsAFaultTheLaserGoesOffAndTheHostsLeaseIsRestored) {
  std::string error;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {}, Seconds());
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.lease_confirmed(); }, 3));
  c.SetLaser(true, Seconds());
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(true); }, 3));
  // printf '\x81\x11\x07\xd0' > DIR/controller: a lease of 2000 ms reaches the controller.
  const auto forged = protocol::Encode({uint8_t(protocol::PacketType::kLaserLease), 2000});
  server_->InjectTowardsController({forged.begin(), forged.end()});
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().lease_faults > 0; }, 3));
  EXPECT_FALSE(c.laser_commanded()) << "a lease that is not the host's switches the laser off";
  bool logged = false;
  for (const auto& e : c.log())
    logged |= e.problem && e.text.find("lease of 2000 ms, not 250") != std::string::npos;
  EXPECT_TRUE(logged);
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.lease_confirmed(); }, 3))
      << "250 ms sent again";
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(false); }, 3));
  EXPECT_DOUBLE_EQ(server_->LeaseS(), 0.25);
}

// The forged lease arrives while the laser is lit and the host stops at once (SIGSTOP 10 ms
// later, before it could read the reply): the light still ends one lease after the last
// renewal, because a longer lease never stretches a light that is on. Timed by the simulated
// controller's own clock: its span, not the test's.
TEST_F(DeviceServerTest, AForgedLongerLeaseNeverStretchesALightAlreadyOn) {
  std::string error;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {}, Seconds());
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.lease_confirmed(); }, 3));
  c.SetLaser(true, Seconds());
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(true); }, 3));
  const auto forged = protocol::Encode({uint8_t(protocol::PacketType::kLaserLease), 2000});
  server_->InjectTowardsController({forged.begin(), forged.end()});
  // The host is stopped: no tick, no renewal. Wait (on the device's own state) for the dark.
  const auto lit = [&] {
    const auto spans = server_->LaserSpans();
    return !spans.empty() && spans.back().second < 0;
  };
  for (const double end = Seconds() + 5; lit() && Seconds() < end;) {
    pollfd none{-1, 0, 0};
    ::poll(&none, 0, 5);
  }
  const auto spans = server_->LaserSpans();
  ASSERT_EQ(spans.size(), 1u);
  ASSERT_GE(spans[0].second, 0) << "still lit";
  // One lease after the last renewal the host wrote (every third of a lease): under 0.35 s
  // from the light's start; 2 s if the forged lease had held.
  EXPECT_LT(spans[0].second - spans[0].first, 0.25 + 0.25 / 3 + 0.02);
}

TEST_F(DeviceServerTest, TheLaserTurnsItselfOffAtItsLimitWithoutBeingTold) {
  std::string error;
  devices::SafetyLimits limits;
  limits.laser_max_on_s = 0.3;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), limits);
  ASSERT_TRUE(c.link_ok()) << error;
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.lease_confirmed(); }, 3));
  const double start = Seconds();
  c.SetLaser(true, start);
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(true); }, 3));
  // Nobody says "off": the interlock does, and the controller reports it.
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(false); }, 3));
  EXPECT_GE(Seconds() - start, 0.3);
  EXPECT_FALSE(c.laser_commanded());
  EXPECT_FALSE(server_->Rig().laser_on);
}

TEST_F(DeviceServerTest, ServoCommandsAreClampedAndRateLimitedWithTheLatestWinning) {
  std::string error;
  devices::SafetyLimits limits;
  limits.pan_max = 220;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), limits);
  ASSERT_TRUE(c.link_ok()) << error;
  const double t = Seconds();
  c.Tick(t);
  for (int d = 181; d <= 400; ++d) c.SetPan(d);  // a slider dragged far past the limit
  c.Tick(t + 0.001);                             // still inside the 50 ms interval: nothing
  c.Tick(t + 0.06);                              // one command, the latest, clamped
  int pan_commands = 0;
  for (const auto& e : c.log())
    if (e.sent && e.packet.type == uint8_t(protocol::PacketType::kPanFixed)) {
      ++pan_commands;
      EXPECT_EQ(e.packet.payload, 220);
    }
  EXPECT_EQ(pan_commands, 1);
  EXPECT_TRUE(TickUntil(
      c, [&] { return c.state().pan == std::optional<int>(220); }, 5));
}

TEST_F(DeviceServerTest, QuittingAndUnpluggingLeaveTheLaserOff) {
  std::string error;
  {
    devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {});
    ASSERT_TRUE(TickUntil(
        c, [&] { return c.lease_confirmed(); }, 3));
    c.SetLaser(true, Seconds());
    ASSERT_TRUE(TickUntil(
        c, [&] { return c.state().laser == std::optional<bool>(true); }, 3));
  }  // the controller object goes away: it says "laser off" first
  Port port(server_->controller_path());
  EXPECT_TRUE(port.WaitFor([](const Packet& p) { return p == protocol::Laser(false); },
                           std::chrono::milliseconds(3000)));
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {});
  c.SetLaser(true, Seconds());
  server_->Unplug();
  EXPECT_TRUE(TickUntil(
      c, [&] { return !c.link_ok(); }, 3));
  EXPECT_FALSE(c.laser_commanded());
  EXPECT_FALSE(c.last_error().empty());
}

TEST_F(DeviceServerTest, EmergencyStopTurnsTheLaserOffAndHoldsTheServos) {
  std::string error;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {});
  c.SetLaser(true, Seconds());
  c.SetPan(260);
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().pan && *c.state().pan > 190; }, 3));
  c.EmergencyStop(Seconds());
  const int held = *c.state().pan;
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(false); }, 3));
  TickUntil(
      c, [] { return false; }, 0.3);               // let the servo settle on the hold command
  EXPECT_LE(std::abs(*c.state().pan - held), 10);  // it stopped near where it was, not at 260
  EXPECT_LT(*c.state().pan, 255);
  // Latched until Reset: neither the laser nor the servos obey.
  EXPECT_TRUE(c.stopped());
  c.SetLaser(true, Seconds());
  c.SetPan(100);
  EXPECT_FALSE(c.laser_commanded());
  EXPECT_FALSE(c.pending_pan().has_value());
  EXPECT_NE(c.last_error().find("Reset"), std::string::npos) << c.last_error();
  c.ResetStop();
  c.SetPan(100);
  EXPECT_EQ(c.pending_pan(), 100);
  c.SetLaser(true, Seconds());
  EXPECT_TRUE(c.laser_commanded());
  c.SetLaser(false, Seconds());
}

TEST_F(DeviceServerTest, GarbageOnTheLineIsSkippedAndCountedAndReportsKeepComing) {
  std::string error;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {});
  ASSERT_TRUE(c.link_ok()) << error;
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().sonar_cm[0].has_value(); }, 3));
  // 7 bytes of noise, a header with an unknown type, and a pan report out of range.
  server_->InjectTowardsHost({0x00, 0xFF, 0x13, 0x37, 0x42, 0x81, 0x99, 0x81, 0x01, 0x01, 0x90});
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().bad_packets >= 2; }, 3));
  EXPECT_GE(c.state().garbage_bytes, 5u);
  const size_t packets = c.state().packets;
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().packets > packets + 20; }, 3));  // the stream resynchronised
  int problems = 0;
  for (const auto& e : c.log()) problems += e.problem;
  EXPECT_GE(problems, 3);  // noise, unknown type, out of range: each in the packet log
  EXPECT_TRUE(c.link_ok());
}

TEST_F(DeviceServerTest, AReattachedLinkStartsWithTheLaserOff) {
  std::string error;
  devices::Controller c(devices::OpenSerial(server_->controller_path(), &error), {});
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.lease_confirmed(); }, 3));
  c.SetLaser(true, Seconds());
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(true); }, 3));
  server_->Unplug();
  ASSERT_TRUE(TickUntil(
      c, [&] { return !c.link_ok(); }, 3));
  ASSERT_TRUE(server_->Replug(&error)) << error;
  c.Attach(devices::OpenSerial(server_->controller_path(), &error), Seconds());
  ASSERT_TRUE(c.link_ok()) << error;
  EXPECT_FALSE(c.laser_commanded());
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().laser == std::optional<bool>(false); }, 3));
  c.SetPan(200);
  ASSERT_TRUE(TickUntil(
      c, [&] { return c.state().pan == std::optional<int>(200); }, 5));
  EXPECT_NEAR(server_->Rig().pan_deg, 20, 0.5);  // protocol 200 = 20 deg left of ahead
}

TEST_F(DeviceServerTest, TheHostGloveSendsBuiltInPatternsAndReadsTheAck) {
  std::string error;
  devices::Glove g(devices::OpenSerial(server_->glove_path(), &error));
  ASSERT_TRUE(g.link_ok()) << error;
  const auto sweep = devices::DirectionSweep(devices::Direction::kLeft);
  ASSERT_TRUE(g.Play(sweep, Seconds(), &error)) << error;
  const double end = Seconds() + 3;
  while (!g.last_ack_frames() && Seconds() < end) g.Tick(Seconds(), 10);
  ASSERT_TRUE(g.last_ack_frames());
  EXPECT_EQ(*g.last_ack_frames(), int(sweep.frames.size()));
  const auto received = server_->Patterns();
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0].pattern, sweep);
  // A pattern the protocol cannot carry is refused before anything is sent.
  protocol::GlovePattern too_long;
  too_long.frames.assign(40, protocol::GloveFrame{});
  const size_t logged = g.log().size();
  EXPECT_FALSE(g.Play(too_long, Seconds(), &error));
  EXPECT_NE(error.find("pattern not sent"), std::string::npos) << error;
  EXPECT_EQ(g.log().size(), logged);
}

}  // namespace
}  // namespace lintel::sim
