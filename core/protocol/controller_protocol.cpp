#include "core/protocol/controller_protocol.h"

#include <algorithm>
#include <cstdio>

namespace lintel::protocol {

std::array<uint8_t, 4> Encode(const Packet& p) {
  return {kHeader, p.type, static_cast<uint8_t>(p.payload >> 8),
          static_cast<uint8_t>(p.payload & 0xff)};
}

namespace {
uint16_t Raw(int v) { return static_cast<uint16_t>(static_cast<int16_t>(v)); }
}  // namespace

Packet PanFixed(int d) {
  return {uint8_t(PacketType::kPanFixed), uint16_t(std::clamp(d, 0, int(kPanMax)))};
}
Packet PanRelative(int d) {
  return {uint8_t(PacketType::kPanRelative), Raw(std::clamp(d, -360, 360))};
}
Packet TiltFixed(int d) {
  return {uint8_t(PacketType::kTiltFixed), uint16_t(std::clamp(d, 0, int(kTiltMax)))};
}
Packet TiltRelative(int d) {
  return {uint8_t(PacketType::kTiltRelative), Raw(std::clamp(d, -180, 180))};
}
Packet Laser(bool on) { return {uint8_t(PacketType::kLaser), uint16_t(on ? 1 : 0)}; }
Packet Sonar(int index, int cm) {
  return {uint8_t(int(PacketType::kSonar0) + std::clamp(index, 0, kSonarCount - 1)),
          uint16_t(std::clamp(cm, 0, int(kSonarNoEcho)))};
}

Packet LaserLease(int ms) {
  return {uint8_t(PacketType::kLaserLease),
          uint16_t(std::clamp(ms, int(kLeaseMinMs), int(kLeaseMaxMs)))};
}

int16_t Signed(uint16_t payload) { return static_cast<int16_t>(payload); }

bool IsKnownType(uint8_t t) { return t >= 1 && t <= 17; }

const char* TypeName(uint8_t t) {
  static const char* names[] = {
      "Pan [Fixed]", "Pan [Relative]", "Tilt [Fixed]", "Tilt [Relative]", "Laser",      "Sonar 0",
      "Sonar 1",     "Sonar 2",        "Sonar 3",      "Sonar 4",         "Sonar 5",    "Sonar 6",
      "Sonar 7",     "Sonar 8",        "Gyroscope",    "Accelerometer",   "Laser Lease"};
  return IsKnownType(t) ? names[t - 1] : "unknown";
}

std::optional<std::string> RangeProblem(const Packet& p) {
  const int s = Signed(p.payload);
  switch (static_cast<PacketType>(p.type)) {
    case PacketType::kPanFixed:
      if (p.payload > kPanMax) return "pan " + std::to_string(p.payload) + " deg is outside 0-360";
      return std::nullopt;
    case PacketType::kTiltFixed:
      if (p.payload > kTiltMax)
        return "tilt " + std::to_string(p.payload) + " deg is outside 0-180";
      return std::nullopt;
    case PacketType::kPanRelative:
      if (s < -360 || s > 360) return "relative pan " + std::to_string(s) + " deg is outside +-360";
      return std::nullopt;
    case PacketType::kTiltRelative:
      if (s < -180 || s > 180)
        return "relative tilt " + std::to_string(s) + " deg is outside +-180";
      return std::nullopt;
    case PacketType::kLaser:
      if (p.payload > 1) return "laser value " + std::to_string(p.payload) + " is neither 0 nor 1";
      return std::nullopt;
    case PacketType::kGyroscope:
    case PacketType::kAccelerometer:
      return std::nullopt;
    case PacketType::kLaserLease:
      if (p.payload < kLeaseMinMs || p.payload > kLeaseMaxMs)
        return "laser lease " + std::to_string(p.payload) + " ms is outside 50-2000";
      return std::nullopt;
    default:
      if (p.type >= uint8_t(PacketType::kSonar0) && p.type <= uint8_t(PacketType::kSonar8)) {
        if (p.payload > kSonarNoEcho)
          return "sonar " + std::to_string(p.payload) + " cm is outside 0-645";
        return std::nullopt;
      }
      return "unknown type " + std::to_string(p.type);
  }
}

std::string Describe(const Packet& p) {
  // snprintf rather than string concatenation: GCC 12 warns falsely (-Wrestrict) on the latter.
  char buf[96];
  const int s = Signed(p.payload);
  const char* name = TypeName(p.type);
  switch (static_cast<PacketType>(p.type)) {
    case PacketType::kPanFixed:
    case PacketType::kTiltFixed:
      std::snprintf(buf, sizeof(buf), "%s %u deg", name, p.payload);
      break;
    case PacketType::kPanRelative:
    case PacketType::kTiltRelative:
      std::snprintf(buf, sizeof(buf), "%s %+d deg", name, s);
      break;
    case PacketType::kLaser:
      if (p.payload <= 1)
        std::snprintf(buf, sizeof(buf), "%s %s", name, p.payload ? "on" : "off");
      else
        std::snprintf(buf, sizeof(buf), "%s %u", name, p.payload);
      break;
    case PacketType::kGyroscope:
      std::snprintf(buf, sizeof(buf), "%s %.2f deg/s", name, s / 100.0);
      break;
    case PacketType::kAccelerometer:
      std::snprintf(buf, sizeof(buf), "%s %d mm/s^2", name, s);
      break;
    case PacketType::kLaserLease:
      std::snprintf(buf, sizeof(buf), "%s %u ms", name, p.payload);
      break;
    default:
      if (!IsKnownType(p.type))
        std::snprintf(buf, sizeof(buf), "unknown type %u payload %u", p.type, p.payload);
      else if (p.payload == kSonarNoEcho)
        std::snprintf(buf, sizeof(buf), "%s no echo", name);
      else
        std::snprintf(buf, sizeof(buf), "%s %u cm", name, p.payload);
  }
  std::string d = buf;
  if (auto problem = RangeProblem(p)) d += " (out of range: " + *problem + ")";
  return d;
}

void StreamParser::Feed(std::span<const uint8_t> bytes, std::vector<Event>* events) {
  auto flush_garbage = [&] {
    if (!pending_garbage_) return;
    Event e;
    e.kind = Event::Kind::kGarbage;
    e.bytes = pending_garbage_;
    e.message = std::to_string(pending_garbage_) + " byte(s) before a header skipped";
    events->push_back(e);
    garbage_ += pending_garbage_;
    pending_garbage_ = 0;
  };
  size_t i = 0;
  while (i < bytes.size()) {
    const uint8_t b = bytes[i++];
    if (have_ == 0) {
      if (b == kHeader) {
        flush_garbage();
        buf_[have_++] = b;
      } else {
        ++pending_garbage_;
      }
      continue;
    }
    if (have_ == 1 && !(known_ ? known_(b) : IsKnownType(b))) {
      // The 0x81 was probably noise: report, then rescan from this byte.
      Event e;
      e.kind = Event::Kind::kUnknownType;
      e.packet.type = b;
      e.message = "unknown packet type " + std::to_string(b) + " after a header; resynchronising";
      events->push_back(e);
      ++errors_;
      have_ = 0;
      --i;
      continue;
    }
    buf_[have_++] = b;
    if (have_ < 4) continue;
    have_ = 0;
    Event e;
    e.packet = {buf_[1], static_cast<uint16_t>((buf_[2] << 8) | buf_[3])};
    // Ranges are the controller's; another link's filter (the glove's) checks its own.
    if (auto problem = known_ ? std::nullopt : RangeProblem(e.packet)) {
      e.kind = Event::Kind::kOutOfRange;
      e.message = *problem;
      ++errors_;
    } else {
      ++packets_;
    }
    events->push_back(e);
  }
  flush_garbage();
}

}  // namespace lintel::protocol
