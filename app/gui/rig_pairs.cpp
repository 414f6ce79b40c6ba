#include "app/gui/rig_pairs.h"

#include "app/devices/device_hub.h"

namespace lintel {

RigPairs::RigPairs(DeviceHub* hub, QObject* parent) : QObject(parent), hub_(hub) {
  timer_.setInterval(5);
  connect(&timer_, &QTimer::timeout, this, &RigPairs::Tick);
  connect(hub, &DeviceHub::stoppedChanged, this, [this](bool stopped) {
    if (stopped && active_) {
      Stop();
      emit failed("emergency stop: laser off, pairs ended");
    }
  });
}

RigPairs::~RigPairs() { Stop(); }

bool RigPairs::Start(std::unique_ptr<FrameSource> camera, int pairs,
                     const loop::PairTakerOptions& options, QString* error) {
  Stop();
  if (!hub_->controller().link_ok()) {
    *error = "the controller is not connected (Devices > Device panels)";
    return false;
  }
  if (hub_->stopped()) {
    *error = "the rig is stopped: Reset the emergency stop first";
    return false;
  }
  camera_ = std::move(camera);
  grabber_ = std::make_unique<loop::FrameGrabber>(camera_.get(), true);
  // One taker for the session: the duty cycle counts every pair, whoever asked for it.
  if (!taker_)
    taker_ = std::make_unique<loop::PairTaker>(options);
  else
    taker_->SetOptions(options);
  taker_->Request(pairs);
  devices_.emplace(hub_->controller(), loop::MonotonicS());
  pair_times_.clear();
  active_ = true;
  grabber_->Start();
  timer_.start();
  return true;
}

void RigPairs::Stop() {
  timer_.stop();
  if (!hub_) {  // the hub went first: its destructor switched the laser off
    active_ = false;
    grabber_.reset();
    camera_.reset();
    return;
  }
  if (taker_) {
    const loop::PairTick t = taker_->Stop(loop::MonotonicS());
    if (t.laser) hub_->controller().SetLaser(false, hub_->now_s());
  }
  if (active_) hub_->controller().SetLaser(false, hub_->now_s());
  active_ = false;
  grabber_.reset();  // joins the camera thread before the camera goes
  camera_.reset();
}

double RigPairs::duty() const { return taker_ ? taker_->Duty(loop::MonotonicS()) : 0; }

double RigPairs::pair_rate_hz() const {
  if (pair_times_.size() < 2) return 0;
  return double(pair_times_.size() - 1) / (pair_times_.back() - pair_times_.front());
}

void RigPairs::Tick() {
  if (!active_) return;
  std::optional<loop::Grabbed> g = grabber_->Take(0);
  const double now = loop::MonotonicS();
  devices::Controller& c = hub_->controller();
  const loop::DeviceView view = devices_->Update(c, now);
  std::optional<loop::CameraFrame> frame;
  if (g) frame = std::move(g->frame);
  loop::PairTick tick;
  if (!g && grabber_->ended()) {
    tick = taker_->Stop(now);
    tick.failure = "the camera stopped" +
                   (grabber_->error().empty() ? std::string() : ": " + grabber_->error());
  } else {
    tick = taker_->Step(now, frame, view);
  }
  if (tick.laser) c.SetLaser(*tick.laser, hub_->now_s());
  if (tick.pair) {
    pair_times_.push_back(now);
    if (pair_times_.size() > 10) pair_times_.pop_front();
    emit pairTaken(std::make_shared<const loop::LaserPair>(std::move(*tick.pair)));
  }
  if (!tick.failure.empty()) {
    Stop();
    emit failed(QString::fromStdString(tick.failure));
  } else if (!taker_->busy() && active_) {
    Stop();
    emit finished();
  }
}

}  // namespace lintel
