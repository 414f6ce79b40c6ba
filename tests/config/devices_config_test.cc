// The config's devices and glove sections, and the glove's built-in vocabulary.
#include "core/config/devices_config.h"

#include <gtest/gtest.h>

#include "core/config/config.h"
#include "core/devices/glove_patterns.h"

namespace lintel::devices {
namespace {

std::vector<std::string> Load(const std::string& devices_json, Config* out = nullptr) {
  const std::string text = R"({"lintel_config_version": 1, "devices": )" + devices_json + "}";
  ConfigLoad load = ParseConfig(text, "c.json", Config{});
  if (out && load.config) *out = *load.config;
  return load.errors;
}

TEST(DevicesConfig, RoundTripsThroughTheConfigFile) {
  Config c;
  c.devices.controller = PortChoice{"usb:2341:0043:75735323", 115200};
  c.devices.glove = PortChoice{"/tmp/sim/glove", 57600};
  c.devices.camera = camera::CameraChoice{
      "bus:usb-0000:00:14.0-2", "MJPG", 15, false, {{"gain", 40}, {"brightness", 120}}};
  c.devices.safety.laser_max_on_s = 1.5;
  c.devices.safety.pan_min = 120;
  c.glove_patterns["tap"] = DoorwayVerified();
  ConfigLoad back = ParseConfig(ConfigToJson(c), "c.json", Config{});
  ASSERT_TRUE(back.config) << back.errors.front();
  EXPECT_EQ(back.config->devices.controller, c.devices.controller);
  EXPECT_EQ(back.config->devices.glove, c.devices.glove);
  EXPECT_EQ(back.config->devices.camera, c.devices.camera);
  EXPECT_EQ(back.config->devices.safety.laser_max_on_s, 1.5);
  EXPECT_EQ(back.config->devices.safety.pan_min, 120);
  EXPECT_EQ(back.config->glove_patterns, c.glove_patterns);
}

TEST(DevicesConfig, NamesEveryBadValueAndUnknownKey) {
  const auto errors = Load(R"({
    "controller": {"port": "usb:2341:43", "baud": 12345},
    "glove": {"baud": 9600, "colour": "red"},
    "camera": {"format": "H264", "fps": 60, "controls": {"gain": "high"}},
    "safety": {"laser_max_on_s": 60, "pan_min": 300, "pan_max": 200},
    "sonar": {}
  })");
  std::string all;
  for (const auto& e : errors) all += e + "\n";
  for (const char* want : {
           "c.json: devices.controller.port: 'usb:2341:43' is not usb:VID:PID",
           "devices.controller.baud: 12345 is not one of",
           "devices.glove.colour: unknown key",
           "devices.glove.port: missing",
           "devices.camera.format: 'H264' is not YUYV or MJPG",
           "devices.camera.fps: 60 is not 15 or 30",
           "devices.camera.controls.gain: expected an integer",
           "devices.safety.laser_max_on_s: 60.000000 s is outside (0, 10]",
           "devices.safety.pan_min: pan limits 300..200",
           "devices.sonar: unknown key",
       }) {
    EXPECT_NE(all.find(want), std::string::npos) << "missing: " << want << "\nin:\n" << all;
  }
}

TEST(DevicesConfig, ABadSectionLeavesNoConfig) {
  Config c;
  EXPECT_FALSE(Load(R"({"safety": {"tilt_min": -5}})", &c).empty());
  EXPECT_TRUE(Load(R"({"safety": {"tilt_min": 70}})", &c).empty());
  EXPECT_EQ(c.devices.safety.tilt_min, 70);
  EXPECT_EQ(c.devices.safety.tilt_max, SafetyLimits{}.tilt_max);  // untouched keys keep defaults
}

TEST(GlovePatternsConfig, RefusesPatternsTheGloveCannotPlay) {
  const std::string text = R"({"lintel_config_version": 1, "glove_patterns": {
      "bad": {"repeats": 0, "frames": [{"ms": 100, "tactors": [0,0,0,0,300,0,0,0,0]}]},
      "short": {"frames": [{"ms": 100, "tactors": [1,2,3]}]}}})";
  const ConfigLoad load = ParseConfig(text, "g.json", Config{});
  std::string all;
  for (const auto& e : load.errors) all += e + "\n";
  EXPECT_NE(all.find("glove_patterns.bad.frames[0].tactors[4]: 300 is not an intensity"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("glove_patterns.short.frames[0].tactors: expected 9"), std::string::npos)
      << all;
  EXPECT_FALSE(load.config);
}

// The glove's layout: index = row * 3 + column, row 0 ahead, column 0 left.
int Row(int t) { return t / 3; }
int Col(int t) { return t % 3; }
double MeanOf(const protocol::GloveFrame& f, int (*axis)(int)) {
  double sum = 0, n = 0;
  for (int t = 0; t < 9; ++t)
    if (f.intensity[size_t(t)]) sum += axis(t), ++n;
  return n ? sum / n : -1;
}

TEST(GlovePatterns, DirectionSweepsMoveTowardsTheirDirection) {
  struct Case {
    Direction d;
    int drow, dcol;
  };  // the sign of the movement per step
  for (const Case& c : {Case{Direction::kAhead, -1, 0}, Case{Direction::kLeft, 0, -1},
                        Case{Direction::kRight, 0, 1}, Case{Direction::kAheadLeft, -1, -1},
                        Case{Direction::kAheadRight, -1, 1}, Case{Direction::kBehindLeft, 1, -1},
                        Case{Direction::kBehindRight, 1, 1}}) {
    const auto p = DirectionSweep(c.d);
    ASSERT_FALSE(protocol::PatternProblem(p)) << DirectionName(c.d);
    for (size_t i = 1; i < 3; ++i) {
      const double dr = MeanOf(p.frames[i], Row) - MeanOf(p.frames[i - 1], Row);
      const double dc = MeanOf(p.frames[i], Col) - MeanOf(p.frames[i - 1], Col);
      EXPECT_EQ(dr > 0 ? 1 : dr < 0 ? -1 : 0, c.drow) << DirectionName(c.d) << " step " << i;
      EXPECT_EQ(dc > 0 ? 1 : dc < 0 ? -1 : 0, c.dcol) << DirectionName(c.d) << " step " << i;
    }
  }
}

TEST(GlovePatterns, PulsesQuickenAsTheDoorwayNears) {
  EXPECT_EQ(PulsePeriodMs(10), 1000);
  EXPECT_EQ(PulsePeriodMs(5), 1000);
  EXPECT_EQ(PulsePeriodMs(0.5), 200);
  EXPECT_EQ(PulsePeriodMs(0.1), 200);
  EXPECT_LT(PulsePeriodMs(1.0), PulsePeriodMs(2.0));
  const auto near = DistancePulse(1.0), far = DistancePulse(4.0);
  EXPECT_GT(near.repeats, far.repeats);
  EXPECT_FALSE(protocol::PatternProblem(near));
  EXPECT_FALSE(protocol::PatternProblem(DistancePulse(0)));
}

TEST(GlovePatterns, ObstaclesUseTheOuterTactorTowardsThem) {
  EXPECT_EQ(OuterTactorForBearing(0), 1);    // ahead: top middle
  EXPECT_EQ(OuterTactorForBearing(90), 3);   // left: middle left
  EXPECT_EQ(OuterTactorForBearing(-90), 5);  // right
  EXPECT_EQ(OuterTactorForBearing(180), 7);  // behind
  EXPECT_EQ(OuterTactorForBearing(45), 0);   // ahead-left corner
  EXPECT_EQ(OuterTactorForBearing(-45), 2);
  EXPECT_EQ(OuterTactorForBearing(-160), 7);
  for (int b = -180; b <= 180; b += 15) EXPECT_NE(OuterTactorForBearing(b), 4);  // never the centre
  EXPECT_EQ(DirectionOfBearing(0), Direction::kAhead);
  EXPECT_EQ(DirectionOfBearing(80), Direction::kLeft);
  EXPECT_EQ(DirectionOfBearing(-40), Direction::kAheadRight);
  EXPECT_EQ(DirectionOfBearing(200), Direction::kBehindRight);
}

TEST(GlovePatterns, EveryBuiltInIsPlayableAndNamedOnce) {
  std::set<std::string> names;
  for (const auto& n : BuiltinPatterns()) {
    EXPECT_FALSE(protocol::PatternProblem(n.pattern)) << n.name;
    EXPECT_TRUE(names.insert(n.name).second) << n.name;
  }
  EXPECT_GE(names.size(), 7u + 3u + 1u + 8u);
}

}  // namespace
}  // namespace lintel::devices
