#include "app/devices/device_hub.h"

#include "app/devices/qt_serial_transport.h"

namespace lintel {

namespace {
constexpr int kTickMs = 10;    // interlocks and reports: 100 Hz
constexpr int kRetryMs = 500;  // how often a missing device is looked for
}  // namespace

const char* LinkStatusName(LinkStatus s) {
  switch (s) {
    case LinkStatus::kOff:
      return "not connected";
    case LinkStatus::kSearching:
      return "waiting for the device";
    case LinkStatus::kConnected:
      return "connected";
    case LinkStatus::kLost:
      return "lost, reconnecting";
  }
  return "?";
}

DeviceHub::DeviceHub(const devices::SafetyLimits& limits, QObject* parent)
    : QObject(parent),
      limits_(limits),
      controller_(std::make_unique<devices::Controller>(nullptr, limits)),
      glove_(std::make_unique<devices::Glove>(nullptr)) {
  clock_.start();
  tick_.setInterval(kTickMs);
  connect(&tick_, &QTimer::timeout, this, &DeviceHub::Tick);
  tick_.start();
  retry_.setInterval(kRetryMs);
  connect(&retry_, &QTimer::timeout, this, &DeviceHub::Retry);
  retry_.start();
}

DeviceHub::~DeviceHub() {
  controller_->Detach();  // sends laser off while the link is still there
  glove_->Detach();
}

void DeviceHub::SetStatus(Link* link, LinkStatus s, const QString& message) {
  const bool changed = link->status != s || link->message != message;
  link->status = s;
  link->message = message;
  if (changed) emit statusChanged();
}

void DeviceHub::SetLimits(const devices::SafetyLimits& limits) { limits_ = limits; }

bool DeviceHub::TryOpen(Link* link, bool is_controller) {
  const PortResolution where =
      ResolvePort(QString::fromStdString(link->choice->port), ListPorts(extra_ports_));
  if (where.path.isEmpty()) {
    SetStatus(link, link->status == LinkStatus::kLost ? LinkStatus::kLost : LinkStatus::kSearching,
              where.message);
    return false;
  }
  std::string error;
  auto transport = QtSerialTransport::Open(where.path, link->choice->baud, &error);
  if (!transport) {
    SetStatus(link, link->status == LinkStatus::kLost ? LinkStatus::kLost : LinkStatus::kSearching,
              QString::fromStdString(error));
    return false;
  }
  if (link->status == LinkStatus::kLost) ++link->reconnects;
  link->path = where.path;
  if (is_controller) {
    // A fresh Controller picks up limits changed since the last connect.
    const bool stopped = controller_->stopped();
    if (!(controller_->limits() == limits_)) {
      controller_->Detach();
      controller_ = std::make_unique<devices::Controller>(nullptr, limits_);
    }
    controller_->Attach(std::move(transport), now_s());
    if (stopped) controller_->EmergencyStop(now_s());  // a reconnect does not lift the stop
  } else {
    glove_->Attach(std::move(transport), now_s());
  }
  SetStatus(link, LinkStatus::kConnected, where.message);
  return true;
}

void DeviceHub::Connect(bool is_controller, const devices::PortChoice& choice) {
  Link* link = is_controller ? &ctl_ : &glv_;
  is_controller ? controller_->Detach() : glove_->Detach();
  link->choice = choice;
  link->status = LinkStatus::kSearching;
  TryOpen(link, is_controller);
  emit statusChanged();
}

void DeviceHub::Disconnect(bool is_controller) {
  Link* link = is_controller ? &ctl_ : &glv_;
  is_controller ? controller_->Detach() : glove_->Detach();
  link->choice.reset();
  link->path.clear();
  SetStatus(link, LinkStatus::kOff, "");
}

void DeviceHub::EmergencyStop() {
  controller_->EmergencyStop(now_s());
  glove_->Stop(now_s());
  emit stoppedChanged(true);
  emit ticked();
}

void DeviceHub::ResetStop() {
  controller_->ResetStop();
  emit stoppedChanged(false);
  emit ticked();
}

void DeviceHub::Tick() {
  const double t = now_s();
  controller_->Tick(t, 0);
  glove_->Tick(t, 0);
  if (ctl_.status == LinkStatus::kConnected && !controller_->link_ok())
    SetStatus(&ctl_, LinkStatus::kLost, QString::fromStdString(controller_->last_error()));
  if (glv_.status == LinkStatus::kConnected && !glove_->link_ok())
    SetStatus(&glv_, LinkStatus::kLost, QString::fromStdString(glove_->last_error()));
  emit ticked();
}

void DeviceHub::Retry() {
  if (ctl_.choice && ctl_.status != LinkStatus::kConnected) TryOpen(&ctl_, true);
  if (glv_.choice && glv_.status != LinkStatus::kConnected) TryOpen(&glv_, false);
}

}  // namespace lintel
