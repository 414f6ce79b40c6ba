#include "core/devices/controller.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace lintel::devices {
namespace {

class PosixSerial : public Transport {
 public:
  explicit PosixSerial(int fd) : fd_(fd) {}
  ~PosixSerial() override {
    if (fd_ >= 0) ::close(fd_);
  }
  bool Write(std::span<const uint8_t> bytes) override {
    size_t done = 0;
    while (fd_ >= 0 && done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return Fail("write");
      done += size_t(n);
    }
    return fd_ >= 0;
  }
  std::vector<uint8_t> Read(int timeout_ms) override {
    std::vector<uint8_t> out;
    if (fd_ < 0) return out;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return out;
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) {
      Fail("the device went away");
      return out;
    }
    uint8_t buf[512];
    const ssize_t n = ::read(fd_, buf, sizeof(buf));
    if (n > 0)
      out.assign(buf, buf + n);
    else if (n == 0 || (errno != EAGAIN && errno != EINTR))
      Fail("read");
    return out;
  }
  bool IsOpen() const override { return fd_ >= 0; }
  std::string error() const override { return error_; }

 private:
  bool Fail(const char* what) {
    error_ = std::string(what) + (errno ? std::string(": ") + std::strerror(errno) : std::string());
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  int fd_;
  std::string error_;
};

}  // namespace

std::unique_ptr<Transport> OpenSerial(const std::string& path, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = path + ": " + std::strerror(errno);
    return nullptr;
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    *error = path + ": not a serial device";
    ::close(fd);
    return nullptr;
  }
  ::cfmakeraw(&t);
  ::cfsetspeed(&t, B115200);
  ::tcsetattr(fd, TCSANOW, &t);
  return std::make_unique<PosixSerial>(fd);
}

Controller::Controller(std::unique_ptr<Transport> link, const SafetyLimits& limits, double now_s)
    : link_(std::move(link)), limits_(limits), now_s_(now_s) {
  if (link_ && link_->IsOpen()) Send(protocol::LaserLease(lease_ms()), now_s);
}

Controller::~Controller() {
  if (link_ && link_->IsOpen()) Send(protocol::Laser(false), now_s_);  // never left on
}

void Controller::Log(double now_s, bool sent, const protocol::Packet& p) {
  log_.push_back({now_s, sent, p, protocol::Describe(p)});
  ++log_serial_;
  if (log_.size() > 2000) log_.pop_front();
}

std::optional<protocol::Packet> Controller::last_sent(protocol::PacketType type) const {
  return last_sent_[size_t(type)];
}

void Controller::Attach(std::unique_ptr<Transport> link, double now_s) {
  link_ = std::move(link);
  garbage_before_ = state_.garbage_bytes;
  bad_before_ = state_.bad_packets;
  packets_before_ = state_.packets;
  parser_ = protocol::StreamParser();
  failed_ = false;
  error_.clear();
  pending_pan_.reset();
  pending_tilt_.reset();
  const size_t uncommanded = state_.uncommanded_laser;
  state_ = {};
  state_.uncommanded_laser = uncommanded;
  stray_on_ = false;
  lease_confirmed_ = false;
  state_.lease_faults = 0;
  state_.garbage_bytes = garbage_before_;
  state_.bad_packets = bad_before_;
  state_.packets = packets_before_;
  laser_on_ = false;
  Send(protocol::LaserLease(lease_ms()), now_s);
  Send(protocol::Laser(false), now_s);
  laser_off_sent_s_ = now_s;
}

void Controller::Detach() {
  if (link_ && link_->IsOpen()) Send(protocol::Laser(false), now_s_);
  link_.reset();
  laser_on_ = false;
  failed_ = true;
  error_ = "disconnected";
}

void Controller::Send(const protocol::Packet& p, double now_s) {
  // Logged as sent only once written: a packet for a link that is down never left the host.
  const auto bytes = protocol::Encode(p);
  if (!link_ || failed_ || !link_->Write(bytes)) {
    failed_ = true;
    if (link_ && !link_->error().empty()) error_ = link_->error();
    if (error_.empty()) error_ = "no link";
    return;
  }
  Log(now_s, true, p);
  last_sent_[p.type] = p;
  if (p.type == uint8_t(protocol::PacketType::kLaser))
    (p.payload ? laser_renewed_s_ : laser_off_sent_s_) = now_s;
}

void Controller::SetPan(int degrees) {
  if (stopped_) {
    error_ = "emergency stop: the servos are held until Reset";
    return;
  }
  pending_pan_ = std::clamp(degrees, limits_.pan_min, limits_.pan_max);
}
void Controller::SetTilt(int degrees) {
  if (stopped_) {
    error_ = "emergency stop: the servos are held until Reset";
    return;
  }
  pending_tilt_ = std::clamp(degrees, limits_.tilt_min, limits_.tilt_max);
}

void Controller::SetLaser(bool on, double now_s) {
  if (on && stopped_) {
    error_ = "emergency stop: the laser stays off until Reset";
    return;
  }
  if (on && !lease_confirmed_) {
    error_ = state_.lease_ms
                 ? "the controller holds a laser lease of " + std::to_string(*state_.lease_ms) +
                       " ms, not the " + std::to_string(lease_ms()) + " ms set: the laser stays off"
                 : "the controller has not confirmed the laser lease yet: the laser "
                   "stays off";
    return;
  }
  if (on && !laser_on_) laser_since_s_ = now_s;
  laser_on_ = on;
  Send(protocol::Laser(on), now_s);
}

void Controller::EmergencyStop(double now_s) {
  stopped_ = true;
  laser_on_ = false;
  Send(protocol::Laser(false), now_s);
  // Hold the servos: drop what is pending and command where they are now.
  pending_pan_.reset();
  pending_tilt_.reset();
  if (state_.pan) Send(protocol::PanFixed(*state_.pan), now_s);
  if (state_.tilt) Send(protocol::TiltFixed(*state_.tilt), now_s);
}

double Controller::laser_remaining_s(double now_s) const {
  return laser_on_ ? std::max(0.0, limits_.laser_max_on_s - (now_s - laser_since_s_)) : 0.0;
}

void Controller::Tick(double now_s, int read_timeout_ms) {
  now_s_ = now_s;
  // The on-time interlock: whatever the caller does or forgets, the laser goes off.
  if (laser_on_ && now_s - laser_since_s_ >= limits_.laser_max_on_s) SetLaser(false, now_s);
  // The lease: renewed three times per lease, so one lost packet does not switch it off.
  if (laser_on_ && now_s - laser_renewed_s_ >= limits_.laser_lease_s / 3)
    Send(protocol::Laser(true), now_s);
  if (now_s - last_servo_s_ >= limits_.servo_interval_s && (pending_pan_ || pending_tilt_)) {
    if (pending_pan_) Send(protocol::PanFixed(*pending_pan_), now_s);
    if (pending_tilt_) Send(protocol::TiltFixed(*pending_tilt_), now_s);
    pending_pan_.reset();
    pending_tilt_.reset();
    last_servo_s_ = now_s;
  }
  if (!link_ || !link_->IsOpen()) {
    failed_ = true;
    laser_on_ = false;  // the controller loses the laser with the link (and the host forgets it)
    return;
  }
  const std::vector<uint8_t> bytes = link_->Read(read_timeout_ms);
  if (!link_->IsOpen()) {
    failed_ = true;
    error_ = link_->error();
    laser_on_ = false;
    return;
  }
  std::vector<protocol::StreamParser::Event> events;
  parser_.Feed(bytes, &events);
  state_.garbage_bytes = garbage_before_ + parser_.garbage_bytes();
  state_.bad_packets = bad_before_ + parser_.errors();
  state_.packets = packets_before_ + parser_.packets();
  for (const auto& e : events) {
    if (e.kind != protocol::StreamParser::Event::Kind::kPacket) {
      log_.push_back({now_s, false, e.packet, e.message, true, e.bytes});
      ++log_serial_;
      if (log_.size() > 2000) log_.pop_front();
      continue;
    }
    const protocol::Packet& p = e.packet;
    Log(now_s, false, p);
    using protocol::PacketType;
    const auto type = static_cast<PacketType>(p.type);
    if (type == PacketType::kPanFixed)
      state_.pan = p.payload;
    else if (type == PacketType::kTiltFixed)
      state_.tilt = p.payload;
    else if (type == PacketType::kLaser) {
      state_.laser = p.payload == 1;
      state_.laser_reported_s = now_s;
      // On, though the host said off (a forged or corrupted command, a firmware fault): off
      // again now, and counted. The grace covers an "on" report sent before our off arrived.
      if (p.payload == 1 && !laser_on_ && now_s - laser_off_sent_s_ > kReportGraceS) {
        if (!stray_on_) {  // one fault per episode, however many reports it spans
          ++state_.uncommanded_laser;
          log_.push_back({now_s, false, p,
                          "fault: laser reported on without a command; switched off", true, 0});
          ++log_serial_;
        }
        stray_on_ = true;
        Send(protocol::Laser(false), now_s);
      }
      if (p.payload == 0) stray_on_ = false;
    } else if (type == PacketType::kLaserLease) {
      state_.lease_ms = p.payload;
      lease_confirmed_ = p.payload == lease_ms();
      if (!lease_confirmed_) {
        // Not the lease the host set (a forged or corrupted lease packet reached the
        // controller, or it was reset): a fault; the laser goes off and stays off until the
        // controller confirms the host's lease again, which is sent at once.
        ++state_.lease_faults;
        log_.push_back({now_s, false, p,
                        "fault: the controller holds a laser lease of " +
                            std::to_string(p.payload) + " ms, not " + std::to_string(lease_ms()) +
                            "; laser off, lease sent again",
                        true, 0});
        ++log_serial_;
        if (log_.size() > 2000) log_.pop_front();
        laser_on_ = false;
        Send(protocol::Laser(false), now_s);
        Send(protocol::LaserLease(lease_ms()), now_s);
      }
    } else if (type == PacketType::kGyroscope)
      state_.gyro_deg_s = protocol::Signed(p.payload) / 100.0;
    else if (type == PacketType::kAccelerometer)
      state_.accel_mm_s2 = protocol::Signed(p.payload);
    else if (p.type >= uint8_t(PacketType::kSonar0) && p.type <= uint8_t(PacketType::kSonar8))
      state_.sonar_cm[size_t(p.type - uint8_t(PacketType::kSonar0))] = p.payload;
  }
}

}  // namespace lintel::devices
