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
      if (!protocol::RangeProblem(p)) lease_s_ = p.payload / 1000.0;
      {
        const auto b = protocol::Encode(protocol::LaserLease(int(std::lround(lease_s_ * 1000))));
        replies_.insert(replies_.end(), b.begin(), b.end());
      }
      return;
    case PacketType::kLaser:
      if (p.payload == 1) last_on_packet_s_ = now_s;  // renews the lease
      if (laser_dead_) break;
      if ((p.payload == 1) != laser_target_ || laser_switch_at_ >= 0) {
        laser_target_ = p.payload == 1;
        laser_switch_at_ = now_s + params_.laser_delay_s;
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

std::vector<uint8_t> ControllerSim::Advance(double now_s) {
  std::vector<uint8_t> out;
  out.swap(replies_);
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
  if (!laser_dead_ && (laser_ || laser_target_) && now_s - last_on_packet_s_ > lease_s_) {
    const bool was_on = laser_;
    laser_ = laser_target_ = false;
    laser_switch_at_ = -1;
    ++lease_expiries_;
    if (was_on) {
      const auto b = protocol::Encode(protocol::Laser(false));
      out.insert(out.end(), b.begin(), b.end());
    }
  }
  if (laser_switch_at_ >= 0 && now_s >= laser_switch_at_) {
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

void ControllerSim::HostGone(double now_s) {
  (void)now_s;
  if (laser_dead_) return;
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
