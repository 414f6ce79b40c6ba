// The main controller's packet protocol (thesis section 4.4, tables 4.1 and 4.2): 32 bits,
// sent as four bytes in the order of table 4.1: header 0x81, type, payload high byte,
// payload low byte (big-endian). Pure functions over bytes; no I/O.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lintel::protocol {

inline constexpr uint8_t kHeader = 0x81;

// Table 4.2. Units and signedness are ours where the thesis is silent (see the README).
enum class PacketType : uint8_t {
  kPanFixed = 1,     // host->ctl: pan to N degrees, 0-360, 180 = straight ahead, > 180 left.
                     // ctl->host: the pan servo's current position, same units.
  kPanRelative = 2,  // host->ctl: pan by N degrees, signed (two's complement), + = left
  kTiltFixed = 3,  // host->ctl: tilt to N degrees, 0-180, 90 = level, > 90 up; ctl->host: position
  kTiltRelative = 4,  // host->ctl: tilt by N degrees, signed, + = up
  kLaser = 5,         // host->ctl: 1 on, 0 off. ctl->host: the laser's actual state
  kSonar0 = 6,        // ctl->host: sonar 0-8 range in cm, 0-645 (645 = no echo)
  kSonar8 = 14,
  kGyroscope = 15,      // ctl->host: yaw rate, signed, 0.01 deg/s per count, + = turning left
  kAccelerometer = 16,  // ctl->host: forward acceleration, signed, mm/s^2 per count
  // host->ctl: the laser lease in ms (kLeaseMinMs-kLeaseMaxMs). The controller keeps the laser
  // on only while "Laser 1" packets keep coming: one at least every lease ms renews it, and
  // when they stop (host hung, cable out, a single forged or bit-flipped "on") the controller
  // switches the laser off by itself. Until told, the lease is kLeaseDefaultMs.
  // ctl->host: the lease now in force, in reply.
  kLaserLease = 17,
};

inline constexpr int kSonarCount = 9;
// Sonar i points at kSonarBearingDeg[i] from the chair's heading, degrees, positive left.
inline constexpr double kSonarBearingDeg[kSonarCount] = {0, 40, -40, 80, -80, 120, -120, 160, -160};
inline constexpr uint16_t kSonarNoEcho = 645;  // cm: the sensor's maximum range
inline constexpr uint16_t kPanCentre = 180, kPanMax = 360, kTiltCentre = 90, kTiltMax = 180;
inline constexpr uint16_t kLeaseMinMs = 50, kLeaseMaxMs = 2000, kLeaseDefaultMs = 250;

struct Packet {
  uint8_t type = 0;
  uint16_t payload = 0;
  bool operator==(const Packet&) const = default;
};

std::array<uint8_t, 4> Encode(const Packet& p);
Packet PanFixed(int degrees);      // degrees clamped to 0-360
Packet PanRelative(int degrees);   // clamped to +-360
Packet TiltFixed(int degrees);     // clamped to 0-180
Packet TiltRelative(int degrees);  // clamped to +-180
Packet Laser(bool on);
Packet LaserLease(int ms);        // clamped to kLeaseMinMs-kLeaseMaxMs
Packet Sonar(int index, int cm);  // index 0-8, cm clamped to 0-645

int16_t Signed(uint16_t payload);  // two's complement view of a payload
bool IsKnownType(uint8_t type);
const char* TypeName(uint8_t type);  // "Pan [Fixed]" ... as table 4.2; "unknown" otherwise
// "Pan [Fixed] 180 deg", "Sonar 3 212 cm", "Laser on"; flags out-of-range values.
std::string Describe(const Packet& p);
// Why a packet's value is out of range for its type, or nullopt when it is fine.
std::optional<std::string> RangeProblem(const Packet& p);

// Incremental parser for a byte stream in arbitrary chunks. Bytes before a header are
// skipped and counted; an unknown type drops that header byte and resynchronises on the
// next 0x81; an out-of-range value is reported with its packet. Never reads past the input.
class StreamParser {
 public:
  struct Event {
    enum class Kind { kPacket, kOutOfRange, kUnknownType, kGarbage } kind = Kind::kPacket;
    Packet packet;     // kPacket, kOutOfRange (the packet as received), kUnknownType (type only)
    size_t bytes = 0;  // kGarbage: how many bytes were skipped
    std::string message;
  };

  // `known` says which type bytes are packets on this link (the controller's by default,
  // with their range checks; the glove's link passes its own and checks values itself).
  using TypeFilter = bool (*)(uint8_t type);
  explicit StreamParser(TypeFilter known = nullptr) : known_(known) {}

  // Appends events for every complete packet or problem in `bytes`.
  void Feed(std::span<const uint8_t> bytes, std::vector<Event>* events);
  size_t garbage_bytes() const { return garbage_; }
  size_t packets() const { return packets_; }
  size_t errors() const { return errors_; }

 private:
  TypeFilter known_ = nullptr;
  std::array<uint8_t, 4> buf_{};
  size_t have_ = 0;  // bytes of the current packet, header included
  size_t pending_garbage_ = 0;
  size_t garbage_ = 0, packets_ = 0, errors_ = 0;
};

}  // namespace lintel::protocol
