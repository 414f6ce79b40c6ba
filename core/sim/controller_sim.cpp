#include "core/sim/controller_sim.h"

#include <algorithm>
#include <cmath>

#include "core/util/angles.h"

namespace lintel::sim {

using protocol::Packet;
using protocol::PacketType;

ControllerSim::ControllerSim(const World& world, const ControllerSimParams& params, unsigned seed)
    : world_(world), params_(params), rng_(seed) {
  chair_.x = world.scene.path.x;
  chair_.z = world.scene.path.start;
}

void ControllerSim::Receive(std::span<const uint8_t> bytes, double now_s) {
  std::vector<protocol::StreamParser::Event> events;
  parser_.Feed(bytes, &events);
  for (const auto& e : events) {
    if (e.kind == protocol::StreamParser::Event::Kind::kPacket)
      Apply(e.packet, now_s);
    else if (e.kind != protocol::StreamParser::Event::Kind::kGarbage)
      ++rejected_;
  }
}

void ControllerSim::Apply(const Packet& p, double now_s) {
  const int s = protocol::Signed(p.payload);
  switch (static_cast<PacketType>(p.type)) {
    case PacketType::kPanFixed:
      pan_target_ = p.payload;
      break;
    case PacketType::kPanRelative:
      pan_target_ = pan_target_ + s;
      break;
    case PacketType::kTiltFixed:
      tilt_target_ = p.payload;
      break;
    case PacketType::kTiltRelative:
      tilt_target_ = tilt_target_ + s;
      break;
    case PacketType::kLaserLease:
      // A lease in range is taken, but while the laser is lit only a shorter one: a longer one
      // (forged, corrupted) waits for the next "off", so it never stretches a light now on.
      if (!protocol::RangeProblem(p)) {
        const double lease = p.payload / 1000.0;
        if (laser_ && lease > lease_s_)
          pending_lease_s_ = lease;
        else
          lease_s_ = lease, pending_lease_s_ = -1;
      }
      {
        // The reply names the lease it now holds to (the waiting one, if any): the host can
        // tell it is not its own.
        const double told = pending_lease_s_ > 0 ? pending_lease_s_ : lease_s_;
        const auto b = protocol::Encode(protocol::LaserLease(int(std::lround(told * 1000))));
        replies_.insert(replies_.end(), b.begin(), b.end());
      }
      return;
    case PacketType::kLaser:
      if (p.payload == 1) last_on_packet_s_ = now_s;  // renews the lease
      if (laser_dead_) break;
      // A change of target switches after the driver's delay; the same command again (the
      // host repeats "off", renews "on") changes nothing and delays nothing.
      if ((p.payload == 1) != laser_target_) {
        laser_target_ = p.payload == 1;
        laser_switch_at_ = laser_target_ == laser_ ? -1 : now_s + params_.laser_delay_s;
      }
      break;
    default:
      ++rejected_;
      return;  // sensor types are not commands
  }
  // The servos stop at their mechanical limits whatever they are told.
  pan_target_ = std::clamp(pan_target_, params_.pan_min, params_.pan_max);
  tilt_target_ = std::clamp(tilt_target_, params_.tilt_min, params_.tilt_max);
}

bool ControllerSim::LaserLit(double now_s) const {
  return laser_ && (last_ < 0 || now_s - last_ <= params_.watchdog_s);
}

double ControllerSim::LitUntil() const {
  return laser_ ? (last_ < 0 ? 1e300 : last_ + params_.watchdog_s) : -1e300;
}

void ControllerSim::SetLit(bool on, double at_s) {
  if (on && (lit_spans_.empty() || lit_spans_.back().second >= 0)) lit_spans_.push_back({at_s, -1});
  if (!on && !lit_spans_.empty() && lit_spans_.back().second < 0)
    lit_spans_.back().second = std::max(at_s, lit_spans_.back().first);
  if (!on && pending_lease_s_ > 0) lease_s_ = pending_lease_s_, pending_lease_s_ = -1;
}

std::vector<uint8_t> ControllerSim::Advance(double now_s) {
  std::vector<uint8_t> out;
  if (last_ >= 0 && now_s - last_ > params_.watchdog_s) {
    // The main loop stopped for longer than the watchdog allows: the microcontroller was reset
    // then. Its laser driver went dark at that moment; what it had been told is forgotten,
    // the lease is back to its default, and it says so as it starts again.
    const double reset_at = last_ + params_.watchdog_s;
    if (laser_) SetLit(false, reset_at);
    laser_ = laser_target_ = false;
    laser_switch_at_ = -1;
    last_on_packet_s_ = -1e9;
    lease_s_ = protocol::kLeaseDefaultMs / 1000.0;
    pending_lease_s_ = -1;
    ++watchdog_resets_;
    replies_.clear();
    for (const auto& p :
         {protocol::Laser(false), protocol::LaserLease(protocol::kLeaseDefaultMs)}) {
      const auto b = protocol::Encode(p);
      out.insert(out.end(), b.begin(), b.end());
    }
  }
  out.insert(out.end(), replies_.begin(), replies_.end());
  replies_.clear();
  if (last_ < 0) {
    last_ = now_s;
    next_report_ = now_s;
  }
  const double dt = std::max(0.0, now_s - last_);
  last_ = now_s;
  const double step = params_.slew_deg_s * dt;
  const double before = pan_;
  pan_ += std::clamp(pan_target_ - pan_, -step, step);
  tilt_ += std::clamp(tilt_target_ - tilt_, -step, step);
  pan_rate_ = dt > 0 ? (pan_ - before) / dt : 0;
  // The lease: without a renewal for lease_s the laser loses power now (no switching delay).
  if ((laser_ || laser_target_) && now_s - last_on_packet_s_ > lease_s_) {
    const bool was_on = laser_;
    if (was_on) SetLit(false, std::max(last_on_packet_s_ + lease_s_, now_s - dt));
    laser_ = laser_target_ = false;
    laser_switch_at_ = -1;
    ++lease_expiries_;
    if (was_on) {
      const auto b = protocol::Encode(protocol::Laser(false));
      out.insert(out.end(), b.begin(), b.end());
    }
  }
  if (laser_switch_at_ >= 0 && now_s >= laser_switch_at_) {
    if (laser_ != laser_target_) SetLit(laser_target_, laser_switch_at_);
    laser_ = laser_target_;
    laser_switch_at_ = -1;
    const auto b = protocol::Encode(protocol::Laser(laser_));  // reported the moment it switches
    out.insert(out.end(), b.begin(), b.end());
  }
  if (now_s >= next_report_) {
    Report(&out);
    next_report_ += params_.report_period_s;
    if (next_report_ < now_s) next_report_ = now_s + params_.report_period_s;  // after a stall
  }
  return out;
}

void ControllerSim::set_laser_dead(bool dead, double now_s) {
  laser_dead_ = dead;
  if (dead && laser_) {
    SetLit(false, now_s);
    laser_ = false;
    const auto b = protocol::Encode(protocol::Laser(false));
    replies_.insert(replies_.end(), b.begin(), b.end());
  }
  laser_target_ = laser_;
  laser_switch_at_ = -1;
}

void ControllerSim::HostGone(double now_s) {
  if (laser_) SetLit(false, now_s);
  laser_ = laser_target_ = false;
  laser_switch_at_ = -1;
  last_on_packet_s_ = -1e9;
}

int ControllerSim::SonarCm(int i) const {
  // A 15 degree cone as five rays; the nearest echo wins.
  const double bearing = DegToRad(chair_.yaw_deg + kSonarBearingDeg[i]);
  double best = protocol::kSonarNoEcho / 100.0;
  for (int k = -2; k <= 2; ++k) {
    const double a = bearing + DegToRad(k * 3.75);
    const cv::Vec3d dir(-std::sin(a), 0, std::cos(a));
    const double t = CastRay(world_, {chair_.x, params_.sonar_height_m, chair_.z}, dir, best);
    if (t > 0) best = std::min(best, t);
  }
  return static_cast<int>(std::lround(best * 100));
}

void ControllerSim::Report(std::vector<uint8_t>* out) {
  auto put = [&](const Packet& p) {
    const auto b = protocol::Encode(p);
    out->insert(out->end(), b.begin(), b.end());
  };
  put(protocol::PanFixed(static_cast<int>(std::lround(pan_))));
  put(protocol::TiltFixed(static_cast<int>(std::lround(tilt_))));
  put(protocol::Laser(laser_));
  std::normal_distribution<double> noise(0, 1);
  for (int i = 0; i < protocol::kSonarCount; ++i) {
    int cm = SonarCm(i);
    if (cm < protocol::kSonarNoEcho) cm = std::clamp(cm + int(std::lround(noise(rng_))), 0, 644);
    put(protocol::Sonar(i, cm));
  }
  // The chair drives straight: the gyro reads its bias and noise, the accelerometer the
  // vibration of the floor.
  put({uint8_t(PacketType::kGyroscope), uint16_t(int16_t(std::lround(5 + 20 * noise(rng_))))});
  put({uint8_t(PacketType::kAccelerometer), uint16_t(int16_t(std::lround(60 * noise(rng_))))});
}

LinkRig ControllerSim::Rig() const {
  return {pan_ - protocol::kPanCentre, tilt_ - protocol::kTiltCentre, pan_rate_, laser_};
}

}  // namespace lintel::sim
