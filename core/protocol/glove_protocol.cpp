#include "core/protocol/glove_protocol.h"

namespace lintel::protocol {

int GlovePattern::TotalMs() const {
  int ms = 0;
  for (const GloveFrame& f : frames) ms += f.duration_ms;
  return ms * repeats;
}

std::optional<std::string> PatternProblem(const GlovePattern& p) {
  if (p.frames.empty()) return "a pattern needs at least one frame";
  if (p.frames.size() > kMaxGloveFrames)
    return std::to_string(p.frames.size()) + " frames; the glove holds at most 32";
  for (size_t i = 0; i < p.frames.size(); ++i)
    if (p.frames[i].duration_ms < 1 || p.frames[i].duration_ms > kMaxFrameMs)
      return "frame " + std::to_string(i) + ": duration " +
             std::to_string(p.frames[i].duration_ms) + " ms is outside 1-10000";
  if (p.repeats < 1 || p.repeats > 255)
    return "repeats " + std::to_string(p.repeats) + " is outside 1-255";
  return std::nullopt;
}

std::vector<Packet> EncodePattern(const GlovePattern& p) {
  std::vector<Packet> out;
  if (PatternProblem(p)) return out;
  for (const GloveFrame& f : p.frames) {
    for (int m = 0; m < kTactors; ++m)
      out.push_back({uint8_t(int(GloveType::kMotor0) + m), f.intensity[m]});
    out.push_back({uint8_t(GloveType::kFrameEnd), uint16_t(f.duration_ms)});
  }
  out.push_back({uint8_t(GloveType::kPlay), uint16_t(p.repeats)});
  return out;
}

std::vector<uint8_t> PatternBytes(const GlovePattern& p) {
  std::vector<uint8_t> bytes;
  for (const Packet& k : EncodePattern(p)) {
    const auto b = Encode(k);
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  return bytes;
}

Packet GloveStop() { return {uint8_t(GloveType::kStop), 0}; }

bool IsGloveType(uint8_t t) {
  return t >= uint8_t(GloveType::kMotor0) && t <= uint8_t(GloveType::kAck);
}

std::string DescribeGlove(const Packet& p) {
  if (p.type >= uint8_t(GloveType::kMotor0) && p.type <= uint8_t(GloveType::kMotor8))
    return "Tactor " + std::to_string(p.type - 0x20) + " intensity " + std::to_string(p.payload);
  switch (static_cast<GloveType>(p.type)) {
    case GloveType::kFrameEnd:
      return "Frame end " + std::to_string(p.payload) + " ms";
    case GloveType::kPlay:
      return "Play x" + std::to_string(p.payload);
    case GloveType::kStop:
      return "Stop";
    case GloveType::kAck:
      return p.payload & 0x8000 ? "Ack error " + std::to_string(p.payload & 0x7fff)
                                : "Ack " + std::to_string(p.payload) + " frames";
    default:
      return "unknown glove type " + std::to_string(p.type);
  }
}

void GloveDecoder::Feed(std::span<const uint8_t> bytes, std::vector<Event>* events) {
  for (const uint8_t b : bytes) {
    if (buf_.empty() && b != kHeader) {
      ++garbage_;
      continue;
    }
    buf_.push_back(b);
    if (buf_.size() == 2 && !IsGloveType(b)) {
      events->push_back({Event::Kind::kError,
                         {},
                         "unknown glove packet type " + std::to_string(b),
                         {uint8_t(GloveType::kAck), 0x8002}});
      buf_.clear();
      if (b == kHeader) buf_.push_back(b);  // it may start the next packet
      continue;
    }
    if (buf_.size() < 4) continue;
    OnPacket({buf_[1], uint16_t((buf_[2] << 8) | buf_[3])}, events);
    buf_.clear();
  }
}

void GloveDecoder::OnPacket(const Packet& p, std::vector<Event>* events) {
  auto error = [&](const std::string& message, uint16_t code) {
    events->push_back(
        {Event::Kind::kError, {}, message, {uint8_t(GloveType::kAck), uint16_t(0x8000 | code)}});
  };
  if (p.type >= uint8_t(GloveType::kMotor0) && p.type <= uint8_t(GloveType::kMotor8)) {
    if (p.payload > 255)
      return error("tactor intensity " + std::to_string(p.payload) + " is outside 0-255", 2);
    building_.intensity[p.type - 0x20] = static_cast<uint8_t>(p.payload);
    return;
  }
  switch (static_cast<GloveType>(p.type)) {
    case GloveType::kFrameEnd:
      if (p.payload < 1 || p.payload > kMaxFrameMs)
        return error("frame duration " + std::to_string(p.payload) + " ms is outside 1-10000", 2);
      if (frames_.size() >= kMaxGloveFrames) return error("more than 32 frames", 1);
      building_.duration_ms = p.payload;
      frames_.push_back(building_);
      building_ = GloveFrame();
      return;
    case GloveType::kPlay: {
      if (frames_.empty()) return error("play without frames", 3);
      if (p.payload < 1 || p.payload > 255)
        return error("repeats " + std::to_string(p.payload) + " is outside 1-255", 2);
      Event e;
      e.kind = Event::Kind::kPlay;
      e.pattern.frames = std::move(frames_);
      e.pattern.repeats = p.payload;
      e.ack = {uint8_t(GloveType::kAck), uint16_t(e.pattern.frames.size())};
      frames_.clear();
      events->push_back(std::move(e));
      return;
    }
    case GloveType::kStop:
      frames_.clear();
      building_ = GloveFrame();
      events->push_back({Event::Kind::kStop, {}, "", {uint8_t(GloveType::kAck), 0}});
      return;
    default:
      return error("glove received a glove-to-host packet type " + std::to_string(p.type), 2);
  }
}

}  // namespace lintel::protocol
