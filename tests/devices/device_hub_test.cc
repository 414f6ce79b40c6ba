// The GUI's device layer (Qt SerialPort) end to end over real pseudo-terminals against the
// simulated controller and glove: commands reach the servo, the interlocks act on their
// own, an unplug is noticed and the link comes back by itself, line noise is counted.
#include "app/devices/device_hub.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <filesystem>
#include <optional>

#include "app/devices/qt_serial_transport.h"
#include "app/devices/serial_ports.h"
#include "core/devices/glove_patterns.h"
#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

// Runs the event loop until `done` holds or `seconds` pass (waits on events, no sleeps).
template <typename F>
bool Until(F done, double seconds) {
  QElapsedTimer t;
  t.start();
  while (double(t.elapsed()) < seconds * 1000) {
    if (done()) return true;
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 10);
  }
  return done();
}

class DeviceHubTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("hub");
    dir_ = tmp_->path() / "link";  // made by the server
    std::string error;
    server_ =
        sim::DeviceServer::Start({dir_.string(), *sim::BuiltinScene("corridor"), {}, ""}, &error);
    ASSERT_TRUE(server_) << error;
  }
  void TearDown() override {
    server_.reset();
    tmp_.reset();
  }
  devices::PortChoice Controller() const { return {server_->controller_path(), 115200}; }
  devices::PortChoice Glove() const { return {server_->glove_path(), 115200}; }
  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
  std::unique_ptr<sim::DeviceServer> server_;
};

TEST_F(DeviceHubTest, APanCommandMovesTheSimulatedServo) {
  DeviceHub hub({});
  hub.ConnectController(Controller());
  ASSERT_EQ(hub.controller_link().status, LinkStatus::kConnected)
      << hub.controller_link().message.toStdString();
  hub.controller().SetPan(220);
  ASSERT_TRUE(Until([&] { return hub.controller().state().pan == std::optional<int>(220); }, 5));
  EXPECT_NEAR(server_->Rig().pan_deg, 40, 0.5);  // protocol 220 = 40 deg left of ahead
  const auto sent = hub.controller().last_sent(protocol::PacketType::kPanFixed);
  ASSERT_TRUE(sent);
  EXPECT_EQ(protocol::Encode(*sent), (std::array<uint8_t, 4>{0x81, 0x01, 0x00, 0xDC}));
}

TEST_F(DeviceHubTest, TheLaserTurnsItselfOffAtTheLimitWithoutBeingTold) {
  devices::SafetyLimits limits;
  limits.laser_max_on_s = 0.4;
  DeviceHub hub(limits);
  hub.ConnectController(Controller());
  ASSERT_TRUE(Until([&] { return hub.controller().lease_confirmed(); }, 3));
  const double start = hub.now_s();
  hub.controller().SetLaser(true, start);
  ASSERT_TRUE(Until([&] { return server_->Rig().laser_on; }, 3));
  // Nobody says "off": the hub's tick runs the interlock.
  ASSERT_TRUE(Until([&] { return !server_->Rig().laser_on; }, 3));
  EXPECT_GE(hub.now_s() - start, 0.4);
  EXPECT_FALSE(hub.controller().laser_commanded());
}

TEST_F(DeviceHubTest, AnUnpluggedControllerIsNoticedAndReconnectsByItself) {
  DeviceHub hub({});
  hub.ConnectController(Controller());
  ASSERT_EQ(hub.controller_link().status, LinkStatus::kConnected);
  ASSERT_TRUE(Until([&] { return hub.controller().lease_confirmed(); }, 3));
  hub.controller().SetLaser(true, hub.now_s());
  ASSERT_TRUE(Until([&] { return server_->Rig().laser_on; }, 3));
  server_->Unplug();
  ASSERT_TRUE(Until([&] { return hub.controller_link().status == LinkStatus::kLost; }, 3));
  EXPECT_FALSE(hub.controller().laser_commanded());
  EXPECT_FALSE(hub.controller_link().message.isEmpty());
  std::string error;
  ASSERT_TRUE(server_->Replug(&error)) << error;  // a new pty behind the same name
  ASSERT_TRUE(Until([&] { return hub.controller_link().status == LinkStatus::kConnected; }, 5));
  EXPECT_EQ(hub.controller_link().reconnects, 1);
  ASSERT_TRUE(
      Until([&] { return hub.controller().state().laser == std::optional<bool>(false); }, 3));
  hub.controller().SetTilt(100);
  EXPECT_TRUE(Until([&] { return hub.controller().state().tilt == std::optional<int>(100); }, 5));
}

TEST_F(DeviceHubTest, GarbageOnTheLineIsSkippedAndCounted) {
  DeviceHub hub({});
  hub.ConnectController(Controller());
  ASSERT_TRUE(Until([&] { return hub.controller().state().packets > 10; }, 3));
  server_->InjectTowardsHost({0xDE, 0xAD, 0xBE, 0xEF, 0x00, 0x81, 0x7F});
  ASSERT_TRUE(Until([&] { return hub.controller().state().garbage_bytes >= 5; }, 3));
  EXPECT_GE(hub.controller().state().bad_packets, 1u);
  const size_t packets = hub.controller().state().packets;
  EXPECT_TRUE(Until([&] { return hub.controller().state().packets > packets + 10; }, 3));
  EXPECT_EQ(hub.controller_link().status, LinkStatus::kConnected);
}

TEST_F(DeviceHubTest, TheGlovePlaysAPatternAndAcknowledges) {
  DeviceHub hub({});
  hub.ConnectGlove(Glove());
  ASSERT_EQ(hub.glove_link().status, LinkStatus::kConnected);
  std::string error;
  const auto pattern = devices::Obstacle(90);
  ASSERT_TRUE(hub.glove().Play(pattern, hub.now_s(), &error)) << error;
  ASSERT_TRUE(Until([&] { return hub.glove().last_ack_frames().has_value(); }, 3));
  EXPECT_EQ(*hub.glove().last_ack_frames(), int(pattern.frames.size()));
  ASSERT_EQ(server_->Patterns().size(), 1u);
  EXPECT_EQ(server_->Patterns()[0].pattern, pattern);
}

TEST_F(DeviceHubTest, AMissingDeviceIsWaitedForAndPickedUpWhenItAppears) {
  server_->Unplug();
  DeviceHub hub({});
  hub.ConnectController(Controller());
  EXPECT_EQ(hub.controller_link().status, LinkStatus::kSearching);
  EXPECT_TRUE(hub.controller_link().message.contains("not present"))
      << hub.controller_link().message.toStdString();
  std::string error;
  ASSERT_TRUE(server_->Replug(&error));
  EXPECT_TRUE(Until([&] { return hub.controller_link().status == LinkStatus::kConnected; }, 5));
}

TEST(SerialPorts, ARememberedUsbDeviceIsFoundWhereverItIsNow) {
  PortEntry uno{"/dev/ttyACM1", 0x2341, 0x0043, "7573532", "Uno", "Arduino"};
  PortEntry other{"/dev/ttyACM0", 0x2341, 0x0043, "1111111", "Uno", "Arduino"};
  PortEntry ftdi{"/dev/ttyUSB0", 0x0403, 0x6001, "", "FT232R", "FTDI"};
  EXPECT_EQ(uno.Identity(), "usb:2341:0043:7573532");
  EXPECT_EQ(ftdi.Identity(), "usb:0403:6001");
  EXPECT_TRUE(uno.Label().contains("2341:0043")) << uno.Label().toStdString();
  EXPECT_TRUE(uno.Label().contains("SN 7573532"));
  const std::vector<PortEntry> ports = {other, uno, ftdi};
  EXPECT_EQ(ResolvePort("usb:2341:0043:7573532", ports).path, "/dev/ttyACM1");  // by serial
  EXPECT_EQ(ResolvePort("usb:0403:6001", ports).path, "/dev/ttyUSB0");
  const auto ambiguous = ResolvePort("usb:2341:0043", ports);
  EXPECT_EQ(ambiguous.path, "/dev/ttyACM0");
  EXPECT_TRUE(ambiguous.message.contains("2 devices match")) << ambiguous.message.toStdString();
  const auto absent = ResolvePort("usb:2341:0043:999", ports);
  EXPECT_TRUE(absent.path.isEmpty());
  EXPECT_TRUE(absent.message.contains("no device usb:2341:0043:999"));
  EXPECT_TRUE(ResolvePort("usb:zz:1", ports).message.contains("not usb:VID:PID"));
  EXPECT_TRUE(ResolvePort("/nonexistent/tty", ports).message.contains("not present"));
}

}  // namespace
}  // namespace lintel

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
