// The tactile glove's protocol. The thesis does not specify it; ours uses the main
// controller's 32-bit packet (0x81, type, 16-bit big-endian payload) so one parser serves
// both links. A pattern is a list of frames, each an intensity for every one of the 3x3
// tactors on the back of the hand plus a duration; the host sends it frame by frame and then
// Play. Tactor index = row * 3 + column, row 0 towards the fingers, column 0 on the thumb side
// of a right hand (so 4 is the centre of the hand).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/protocol/controller_protocol.h"

namespace lintel::protocol {

enum class GloveType : uint8_t {
  kMotor0 = 0x20,  // host->glove: tactor 0-8 intensity for the frame being built, 0-255
  kMotor8 = 0x28,
  kFrameEnd = 0x29,  // host->glove: close the frame; payload its duration, 1-10000 ms
  kPlay = 0x2A,      // host->glove: play the frames built so far; payload repeats, 1-255
  kStop = 0x2B,      // host->glove: all tactors off now and forget the pattern; payload 0
  kAck = 0x2C,       // glove->host: after Play, the number of frames accepted; after an
                     // error 0x8000 | code (1 too many frames, 2 bad value, 3 play w/o frames)
};

inline constexpr int kTactors = 9;
inline constexpr int kMaxGloveFrames = 32;
inline constexpr int kMaxFrameMs = 10000;

struct GloveFrame {
  std::array<uint8_t, kTactors> intensity{};
  int duration_ms = 100;
  bool operator==(const GloveFrame&) const = default;
};

struct GlovePattern {
  std::vector<GloveFrame> frames;
  int repeats = 1;
  bool operator==(const GlovePattern&) const = default;
  int TotalMs() const;
};

// Checks limits: 1-32 frames, durations 1-10000 ms, repeats 1-255.
std::optional<std::string> PatternProblem(const GlovePattern& p);
// Packets for the whole pattern, ending with Play (empty if PatternProblem says no).
std::vector<Packet> EncodePattern(const GlovePattern& p);
std::vector<uint8_t> PatternBytes(const GlovePattern& p);
Packet GloveStop();
bool IsGloveType(uint8_t type);
std::string DescribeGlove(const Packet& p);

// The glove's end: packets in, patterns (and acknowledgements) out. Unknown types and bad
// values are reported and the frame being built is kept; garbage between packets is skipped.
class GloveDecoder {
 public:
  struct Event {
    enum class Kind { kPlay, kStop, kError } kind = Kind::kPlay;
    GlovePattern pattern;  // kPlay
    std::string message;   // kError
    Packet ack;            // what the glove answers
  };
  void Feed(std::span<const uint8_t> bytes, std::vector<Event>* events);
  size_t garbage_bytes() const { return garbage_; }

 private:
  void OnPacket(const Packet& p, std::vector<Event>* events);
  std::vector<uint8_t> buf_;
  GloveFrame building_;
  std::vector<GloveFrame> frames_;
  size_t garbage_ = 0;
};

}  // namespace lintel::protocol
