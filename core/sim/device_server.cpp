#include "core/sim/device_server.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/util/guarded.h"

namespace lintel::sim {
namespace {

double Now() { return SteadyNowS(); }

void WriteAll(int fd, const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return;  // nobody reading and the queue is full: the bytes are dropped
    done += static_cast<size_t>(n);
  }
}

}  // namespace

DeviceServer::DeviceServer(const DeviceServerOptions& options)
    : options_(options),
      world_(BuildWorld(options.scene)),
      controller_(world_, options.controller) {}

bool DeviceServer::OpenPty(Pty* pty, const std::string& link, std::string* error) {
  pty->master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (pty->master < 0 || ::grantpt(pty->master) != 0 || ::unlockpt(pty->master) != 0) {
    *error = std::string("cannot create a pseudo-terminal: ") + std::strerror(errno);
    return false;
  }
  pty->name = ::ptsname(pty->master);
  // Holding the slave open keeps the master readable when no host is connected, and lets us
  // put the line into raw mode (no echo, no newline translation) before anyone opens it.
  pty->held_slave = ::open(pty->name.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (pty->held_slave < 0) {
    *error = pty->name + ": " + std::strerror(errno);
    return false;
  }
  termios t{};
  ::tcgetattr(pty->held_slave, &t);
  ::cfmakeraw(&t);
  ::cfsetspeed(&t, B115200);
  ::tcsetattr(pty->held_slave, TCSANOW, &t);
  std::error_code ec;
  std::filesystem::remove(link, ec);
  std::filesystem::create_symlink(pty->name, link, ec);
  if (ec) {
    *error = link + ": " + ec.message();
    return false;
  }
  return true;
}

void DeviceServer::ClosePty(Pty* pty) {
  if (pty->held_slave >= 0) ::close(pty->held_slave);
  if (pty->master >= 0) ::close(pty->master);
  pty->held_slave = pty->master = -1;
}

std::unique_ptr<DeviceServer> DeviceServer::Start(const DeviceServerOptions& options,
                                                  std::string* error) {
  std::unique_ptr<DeviceServer> s(new DeviceServer(options));
  s->link_ = Link::Open(options.dir, true, error);
  if (!s->link_) return nullptr;
  s->controller_link_ = (std::filesystem::path(options.dir) / "controller").string();
  s->glove_link_ = (std::filesystem::path(options.dir) / "glove").string();
  if (!OpenPty(&s->ctl_, s->controller_link_, error) || !OpenPty(&s->glv_, s->glove_link_, error))
    return nullptr;
  s->controller_pty_ = s->ctl_.name;
  s->glove_pty_ = s->glv_.name;
  if (::pipe2(s->wake_, O_CLOEXEC | O_NONBLOCK) != 0) {
    *error = std::string("pipe: ") + std::strerror(errno);
    return nullptr;
  }
  s->PublishRig();
  s->t0_ = Now();
  s->thread_ = GuardedThread(
      "simulated devices", [p = s.get()] { p->Loop(); },
      [p = s.get()](const std::string& message) {
        std::cerr << "lintel: " << message
                  << "; the simulated devices "
                     "stopped answering\n";
        std::lock_guard<std::mutex> lock(p->mu_);
        p->failure_ = message;
      });
  return s;
}

DeviceServer::~DeviceServer() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  if (wake_[1] >= 0) {
    const char c = 'q';
    (void)!::write(wake_[1], &c, 1);
  }
  if (thread_.joinable()) thread_.join();
  ClosePty(&ctl_);
  ClosePty(&glv_);
  std::error_code ec;
  std::filesystem::remove(controller_link_, ec);
  std::filesystem::remove(glove_link_, ec);
  for (int fd : wake_)
    if (fd >= 0) ::close(fd);
}

void DeviceServer::Unplug() {
  std::lock_guard<std::mutex> lock(mu_);
  ClosePty(&ctl_);
  std::error_code ec;
  std::filesystem::remove(controller_link_, ec);
  controller_.HostGone(Now() - t0_);  // the controller loses its host: the laser goes off
  PublishRig();
  const char c = 'u';
  (void)!::write(wake_[1], &c, 1);
}

bool DeviceServer::Replug(std::string* error) {
  std::lock_guard<std::mutex> lock(mu_);
  if (ctl_.master >= 0) return true;
  if (!OpenPty(&ctl_, controller_link_, error)) return false;
  controller_pty_ = ctl_.name;
  const char c = 'r';
  (void)!::write(wake_[1], &c, 1);
  return true;
}

void DeviceServer::InjectTowardsHost(const std::vector<uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  if (ctl_.master >= 0) WriteAll(ctl_.master, bytes);
}

void DeviceServer::InjectTowardsController(const std::vector<uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  controller_.Receive(bytes, Now() - t0_);
}

void DeviceServer::SetLaserDead(bool dead) {
  std::lock_guard<std::mutex> lock(mu_);
  controller_.set_laser_dead(dead, Now() - t0_);
}

void DeviceServer::BeginFault(SimFaultKind kind) {
  switch (kind) {
    case SimFaultKind::kUnplug:
      Unplug();
      break;
    case SimFaultKind::kNoise:  // a stray byte, a header with a bad type, a packet cut short
      InjectTowardsHost({0x00, 0xFF, 0x81, 0x99, 0x13, 0x81, 0x05, 0x00, 0x07, 0x42});
      break;
    case SimFaultKind::kLaserDead:
      SetLaserDead(true);
      break;
    case SimFaultKind::kLaserForge: {  // 81 05 00 01 arriving at the controller, not sent by us
      const auto b = protocol::Encode(protocol::Laser(true));
      InjectTowardsController({b.begin(), b.end()});
      break;
    }
    case SimFaultKind::kStall:
      break;
  }
}

bool DeviceServer::EndFault(SimFaultKind kind, std::string* error) {
  if (kind == SimFaultKind::kUnplug) return Replug(error);
  if (kind == SimFaultKind::kLaserDead) SetLaserDead(false);
  return true;
}

double DeviceServer::LeaseS() const {
  std::lock_guard<std::mutex> lock(mu_);
  return controller_.lease_s();
}

std::vector<ReceivedPattern> DeviceServer::Patterns() const {
  std::lock_guard<std::mutex> lock(mu_);
  return patterns_;
}

void DeviceServer::SetScene(const Scene& scene) {
  World world = BuildWorld(scene);
  std::lock_guard<std::mutex> lock(mu_);
  world_ = std::move(world);  // the controller model holds a reference to world_: same object
}

std::vector<std::pair<double, double>> DeviceServer::LaserSpans() const {
  std::lock_guard<std::mutex> lock(mu_);
  auto spans = controller_.lit_spans();
  // A span still open is lit only until the watchdog's deadline if the loop has stopped since.
  if (!spans.empty() && spans.back().second < 0 && !controller_.LaserLit(Now() - t0_))
    spans.back().second = controller_.LitUntil();
  return spans;
}

void DeviceServer::PublishRig() {
  LinkRig rig = controller_.Rig();
  rig.laser_until_s = t0_ + controller_.LitUntil();  // the camera's clock (steady, absolute)
  link_->PublishRig(rig);
}

LinkRig DeviceServer::Rig() const {
  std::lock_guard<std::mutex> lock(mu_);
  return controller_.Rig();
}

size_t DeviceServer::garbage_bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return controller_.parser().garbage_bytes();
}

std::string DeviceServer::failure() const {
  std::lock_guard<std::mutex> lock(mu_);
  return failure_;
}

void DeviceServer::Loop() {
  std::ofstream log;
  if (!options_.glove_log.empty()) log.open(options_.glove_log, std::ios::app);
  uint8_t buf[512];
  for (;;) {
    pollfd fds[3];
    int n = 0;
    int ctl_fd, glv_fd;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stop_) return;
      ctl_fd = ctl_.master;
      glv_fd = glv_.master;
    }
    fds[n++] = {wake_[0], POLLIN, 0};
    const int ci = ctl_fd >= 0 ? n : -1;
    if (ctl_fd >= 0) fds[n++] = {ctl_fd, POLLIN, 0};
    const int gi = n;
    fds[n++] = {glv_fd, POLLIN, 0};
    FaultPoint("simulated devices");
    // Wake at least every 5 ms to slew the servos and send reports on time.
    ::poll(fds, static_cast<nfds_t>(n), 5);
    if (fds[0].revents & POLLIN) {
      char drain[16];
      while (::read(wake_[0], drain, sizeof(drain)) > 0) {
      }
    }
    std::lock_guard<std::mutex> lock(mu_);
    if (stop_) return;
    const double now = Now() - t0_;
    if (ci >= 0 && ctl_.master == ctl_fd && (fds[ci].revents & POLLIN)) {
      const ssize_t r = ::read(ctl_fd, buf, sizeof(buf));
      if (r > 0) controller_.Receive({buf, static_cast<size_t>(r)}, now);
    }
    if (fds[gi].revents & POLLIN) {
      const ssize_t r = ::read(glv_fd, buf, sizeof(buf));
      if (r > 0) {
        std::vector<protocol::GloveDecoder::Event> events;
        glove_.Feed({buf, static_cast<size_t>(r)}, &events);
        std::vector<uint8_t> acks;
        for (auto& e : events) {
          const auto b = protocol::Encode(e.ack);
          acks.insert(acks.end(), b.begin(), b.end());
          if (e.kind != protocol::GloveDecoder::Event::Kind::kPlay) continue;
          patterns_.push_back({now, e.pattern});
          if (log) {
            nlohmann::json frames = nlohmann::json::array();
            for (const auto& f : e.pattern.frames)
              frames.push_back({{"intensity", f.intensity}, {"duration_ms", f.duration_ms}});
            log << nlohmann::json{{"time_s", now},
                                  {"repeats", e.pattern.repeats},
                                  {"frames", frames}}
                       .dump()
                << "\n";
            log.flush();
          }
        }
        WriteAll(glv_fd, acks);
      }
    }
    controller_.SetChair(link_->Chair());
    const std::vector<uint8_t> out = controller_.Advance(now);
    if (ctl_.master >= 0 && !out.empty()) WriteAll(ctl_.master, out);
    PublishRig();
  }
}

}  // namespace lintel::sim
