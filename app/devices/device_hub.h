// The chair's controller and glove for the GUI: connects by remembered identity, ticks the
// core's Controller and Glove (so their interlocks run whatever the panels do), notices an
// unplug and reconnects when the device returns. Everything runs on the GUI thread from
// timers; serial I/O never blocks it (reads poll with a zero timeout).
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>

#include "app/devices/serial_ports.h"
#include "core/devices/controller.h"
#include "core/devices/glove.h"

namespace lintel {

enum class LinkStatus { kOff, kSearching, kConnected, kLost };
const char* LinkStatusName(LinkStatus s);

class DeviceHub : public QObject {
  Q_OBJECT
 public:
  explicit DeviceHub(const devices::SafetyLimits& limits, QObject* parent = nullptr);
  ~DeviceHub() override;  // laser off and glove stopped before the links close

  // Remembers the choice and connects now or as soon as the device appears.
  void ConnectController(const devices::PortChoice& choice) { Connect(true, choice); }
  void DisconnectController() { Disconnect(true); }
  void ConnectGlove(const devices::PortChoice& choice) { Connect(false, choice); }
  void DisconnectGlove() { Disconnect(false); }
  // Paths offered beside the system's ports (a simulator's ptys).
  void SetExtraPorts(std::vector<QString> paths) { extra_ports_ = std::move(paths); }
  const std::vector<QString>& extra_ports() const { return extra_ports_; }

  devices::Controller& controller() { return *controller_; }
  devices::Glove& glove() { return *glove_; }
  double now_s() const { return double(clock_.nsecsElapsed()) / 1e9; }
  // Latched (core/devices/controller.h): device commands are refused until ResetStop().
  void EmergencyStop();
  void ResetStop();
  bool stopped() const { return controller_->stopped(); }

  struct Link {
    std::optional<devices::PortChoice> choice;
    LinkStatus status = LinkStatus::kOff;
    QString path;     // where it is connected now
    QString message;  // the last problem or note
    int reconnects = 0;
  };
  const Link& controller_link() const { return ctl_; }
  const Link& glove_link() const { return glv_; }
  // Changes the limits: takes effect on the next connect (the controller is rebuilt then).
  void SetLimits(const devices::SafetyLimits& limits);
  const devices::SafetyLimits& limits() const { return limits_; }

 signals:
  void statusChanged();
  void ticked();  // state, logs or the laser's remaining time may have changed
  void stoppedChanged(bool stopped);

 private:
  void Connect(bool is_controller, const devices::PortChoice& choice);
  void Disconnect(bool is_controller);
  void Tick();
  void Retry();
  bool TryOpen(Link* link, bool controller);
  void SetStatus(Link* link, LinkStatus s, const QString& message);

  devices::SafetyLimits limits_;
  std::unique_ptr<devices::Controller> controller_;
  std::unique_ptr<devices::Glove> glove_;
  Link ctl_, glv_;
  std::vector<QString> extra_ports_;
  QElapsedTimer clock_;
  QTimer tick_, retry_;
};

}  // namespace lintel
