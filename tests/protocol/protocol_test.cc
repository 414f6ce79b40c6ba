// The controller and glove byte protocols: every type both ways, the thesis's example,
// resynchronisation after garbage, and bad values reported without stopping.
#include <gtest/gtest.h>

#include <random>

#include "core/protocol/controller_protocol.h"
#include "core/protocol/glove_protocol.h"

namespace lintel::protocol {
namespace {

using Kind = StreamParser::Event::Kind;

std::vector<uint8_t> Bytes(std::initializer_list<Packet> packets) {
  std::vector<uint8_t> out;
  for (const Packet& p : packets) {
    const auto b = Encode(p);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

TEST(ControllerProtocol, TheThesisExamplePanFixed180) {
  // Table 4.1: 10000001 00000001 0000000010110100 = 0x81, Pan [Fixed], 180 degrees.
  const auto b = Encode(PanFixed(180));
  EXPECT_EQ(b, (std::array<uint8_t, 4>{0x81, 0x01, 0x00, 0xB4}));
  EXPECT_EQ(Describe(PanFixed(180)), "Pan [Fixed] 180 deg");
}

struct Case {
  Packet packet;
  std::array<uint8_t, 4> bytes;
  const char* text;
};

TEST(ControllerProtocol, EveryTypeEncodesAndParsesBack) {
  const std::vector<Case> cases = {
      {PanFixed(0), {0x81, 1, 0, 0}, "Pan [Fixed] 0 deg"},
      {PanFixed(360), {0x81, 1, 0x01, 0x68}, "Pan [Fixed] 360 deg"},
      {PanRelative(-15), {0x81, 2, 0xFF, 0xF1}, "Pan [Relative] -15 deg"},
      {PanRelative(20), {0x81, 2, 0, 20}, "Pan [Relative] +20 deg"},
      {TiltFixed(90), {0x81, 3, 0, 90}, "Tilt [Fixed] 90 deg"},
      {TiltRelative(-5), {0x81, 4, 0xFF, 0xFB}, "Tilt [Relative] -5 deg"},
      {Laser(true), {0x81, 5, 0, 1}, "Laser on"},
      {Laser(false), {0x81, 5, 0, 0}, "Laser off"},
      {Sonar(0, 212), {0x81, 6, 0, 212}, "Sonar 0 212 cm"},
      {Sonar(4, 300), {0x81, 10, 0x01, 0x2C}, "Sonar 4 300 cm"},
      {Sonar(8, 645), {0x81, 14, 0x02, 0x85}, "Sonar 8 no echo"},
      {{15, uint16_t(int16_t(-1234))}, {0x81, 15, 0xFB, 0x2E}, "Gyroscope -12.34 deg/s"},
      {{16, 981}, {0x81, 16, 0x03, 0xD5}, "Accelerometer 981 mm/s^2"},
      {LaserLease(250), {0x81, 17, 0x00, 0xFA}, "Laser Lease 250 ms"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(Encode(c.packet), c.bytes) << c.text;
    EXPECT_EQ(Describe(c.packet), c.text);
    StreamParser parser;
    std::vector<StreamParser::Event> events;
    parser.Feed(c.bytes, &events);
    ASSERT_EQ(events.size(), 1u) << c.text;
    EXPECT_EQ(events[0].kind, Kind::kPacket) << c.text;
    EXPECT_EQ(events[0].packet, c.packet) << c.text;
  }
  for (int t = 6; t <= 14; ++t) EXPECT_EQ(TypeName(uint8_t(t)), "Sonar " + std::to_string(t - 6));
  EXPECT_STREQ(TypeName(17), "Laser Lease");
  EXPECT_STREQ(TypeName(18), "unknown");
}

TEST(ControllerProtocol, ConstructorsClampToTheProtocolRange) {
  EXPECT_EQ(PanFixed(400).payload, 360);
  EXPECT_EQ(TiltFixed(-3).payload, 0);
  EXPECT_EQ(Signed(PanRelative(-999).payload), -360);
  EXPECT_EQ(Sonar(12, 9999), (Packet{14, 645}));
  EXPECT_EQ(LaserLease(10).payload, kLeaseMinMs);
  EXPECT_EQ(LaserLease(99999).payload, kLeaseMaxMs);
  EXPECT_TRUE(RangeProblem({17, 10}));
}

TEST(StreamParser, AnyChunkingGivesTheSameEvents) {
  const auto bytes = Bytes({PanFixed(200), Laser(true), Sonar(3, 111), TiltRelative(-7)});
  StreamParser whole;
  std::vector<StreamParser::Event> a;
  whole.Feed(bytes, &a);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    StreamParser chunked;
    std::vector<StreamParser::Event> b;
    size_t i = 0;
    while (i < bytes.size()) {
      const size_t n = std::min(bytes.size() - i, size_t(rng() % 5));
      chunked.Feed({bytes.data() + i, n}, &b);
      i += n;
    }
    ASSERT_EQ(b.size(), a.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(b[k].packet, a[k].packet);
  }
  EXPECT_EQ(a.size(), 4u);
}

TEST(StreamParser, ResynchronisesAfterGarbageAndReportsBadPackets) {
  std::vector<uint8_t> bytes = {0x00, 0x13, 0x37};  // line noise
  const auto good = Bytes({PanFixed(90)});
  bytes.insert(bytes.end(), good.begin(), good.end());
  bytes.insert(bytes.end(), {0x81, 0x63});            // header with an unknown type
  const auto more = Bytes({{3, 200}, Laser(false)});  // tilt 200 is out of range
  bytes.insert(bytes.end(), more.begin(), more.end());
  StreamParser parser;
  std::vector<StreamParser::Event> events;
  parser.Feed(bytes, &events);
  ASSERT_EQ(events.size(), 6u);
  EXPECT_EQ(events[0].kind, Kind::kGarbage);
  EXPECT_EQ(events[0].bytes, 3u);
  EXPECT_EQ(events[1].kind, Kind::kPacket);
  EXPECT_EQ(events[1].packet, PanFixed(90));
  EXPECT_EQ(events[2].kind, Kind::kUnknownType);
  EXPECT_EQ(events[3].kind, Kind::kGarbage);  // the unknown type byte itself
  EXPECT_EQ(events[4].kind, Kind::kOutOfRange);
  EXPECT_NE(events[4].message.find("tilt 200 deg is outside 0-180"), std::string::npos);
  EXPECT_EQ(events[5].packet, Laser(false));
  EXPECT_EQ(parser.garbage_bytes(), 4u);
  EXPECT_EQ(parser.packets(), 2u);
  EXPECT_EQ(parser.errors(), 2u);
}

TEST(StreamParser, RandomBytesNeverCrashAndValidPacketsSurvive) {
  std::mt19937 rng(7);
  StreamParser parser;
  std::vector<StreamParser::Event> events;
  std::vector<uint8_t> noise(10000);
  for (auto& b : noise) b = uint8_t(rng());
  parser.Feed(noise, &events);
  events.clear();
  parser.Feed(Bytes({Laser(true)}), &events);  // may finish a packet begun in the noise
  parser.Feed(Bytes({Laser(true), PanFixed(181)}), &events);
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[events.size() - 2].packet, Laser(true));
  EXPECT_EQ(events.back().packet, PanFixed(181));
}

TEST(GloveProtocol, PatternsRoundTripAndAreAcknowledged) {
  GlovePattern p;
  GloveFrame f;
  f.intensity = {0, 0, 0, 255, 128, 0, 0, 0, 0};
  f.duration_ms = 150;
  p.frames = {f, GloveFrame{}};
  p.repeats = 3;
  ASSERT_FALSE(PatternProblem(p));
  EXPECT_EQ(EncodePattern(p).size(), 2u * 10 + 1);
  GloveDecoder glove;
  std::vector<GloveDecoder::Event> events;
  const auto bytes = PatternBytes(p);
  for (uint8_t b : bytes) glove.Feed({&b, 1}, &events);  // one byte at a time
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, GloveDecoder::Event::Kind::kPlay);
  EXPECT_EQ(events[0].pattern, p);
  EXPECT_EQ(events[0].ack, (Packet{0x2C, 2}));
  EXPECT_EQ(p.TotalMs(), 3 * 250);
  EXPECT_EQ(DescribeGlove({0x24, 128}), "Tactor 4 intensity 128");
}

TEST(GloveProtocol, BadValuesAndLimitsAreReported) {
  GlovePattern too_long;
  too_long.frames.resize(33);
  EXPECT_NE(PatternProblem(too_long)->find("at most 32"), std::string::npos);
  EXPECT_TRUE(EncodePattern(too_long).empty());
  GloveDecoder glove;
  std::vector<GloveDecoder::Event> events;
  const std::vector<uint8_t> bad = {0x81, 0x2A, 0, 1,   // play with no frames
                                    0x81, 0x20, 1, 0,   // intensity 256
                                    0x81, 0x29, 0, 0,   // zero duration
                                    0x81, 0x05, 0, 1};  // a controller type on the glove
  glove.Feed(bad, &events);
  ASSERT_EQ(events.size(), 4u);
  for (const auto& e : events) {
    EXPECT_EQ(e.kind, GloveDecoder::Event::Kind::kError);
    EXPECT_TRUE(e.ack.payload & 0x8000);
  }
  EXPECT_NE(events[0].message.find("play without frames"), std::string::npos);
  EXPECT_NE(events[1].message.find("256 is outside 0-255"), std::string::npos);
}

}  // namespace
}  // namespace lintel::protocol
