// The device panels in one window: the main controller (manual control, sonars, inertial
// sensors), the glove's patterns, the camera's controls and the packet console. It owns the
// DeviceHub, so the links and their interlocks keep running while the window is hidden.
// "Simulated devices" starts the simulated controller and glove on pseudo-terminals, for a
// bench without the chair.
#pragma once

#include <QWidget>
#include <memory>

#include "app/devices/device_hub.h"
#include "core/config/config.h"

class QLabel;
class QTabWidget;
class QTimer;

namespace lintel {

class DeviceHub;
// What Esc does: closes an open drop-down or menu (and nothing more), else the emergency stop.
void EscapeStop(DeviceHub* hub);

namespace sim {
class DeviceServer;
}
class CameraPanel;
class ControllerPanel;
class GloveEditor;
class PacketConsole;
class SpeechPanel;

class DevicesWindow : public QWidget {
  Q_OBJECT
 public:
  explicit DevicesWindow(QWidget* parent = nullptr);
  ~DevicesWindow() override;

  // The config's devices and glove sections: ports to connect to, limits, patterns.
  void SetConfig(const Config& config, bool connect_now);
  DeviceHub* hub() { return hub_.get(); }
  ControllerPanel* controller_panel() { return controller_; }
  GloveEditor* glove_editor() { return glove_; }
  CameraPanel* camera_panel() { return camera_; }
  PacketConsole* console() { return console_; }
  SpeechPanel* speech_panel() { return speech_; }
  void ShowTab(const QString& name);  // controller, glove, speech, camera, packets

  // Starts the simulated controller and glove (scene: the world its sonars see) and
  // connects to them. False with *error when the ptys cannot be made.
  bool StartSimulatedDevices(const QString& scene, QString* error);
  void StopSimulatedDevices();  // the Start button reads Stop while they run
  bool simulated_devices_running() const { return sim_ != nullptr; }
  QString simulated_dir() const;
  sim::DeviceServer* simulated_server() { return sim_.get(); }

 signals:
  void devicesChanged(const devices::DevicesConfig& devices);  // a port or camera chosen
  void glovePatternsChanged(const devices::GlovePatterns& patterns);
  void simulatedDevicesStarted(const QString& link_dir);
  void simulatedDevicesStopped();
  void useAsSource(const QString& spec);

 private:
  void Refresh();
  std::unique_ptr<DeviceHub> hub_;
  std::unique_ptr<sim::DeviceServer> sim_;
  devices::DevicesConfig devices_;
  QTabWidget* tabs_ = nullptr;
  ControllerPanel* controller_ = nullptr;
  GloveEditor* glove_ = nullptr;
  CameraPanel* camera_ = nullptr;
  PacketConsole* console_ = nullptr;
  SpeechPanel* speech_ = nullptr;
  QLabel* sim_label_ = nullptr;
  QTimer* refresh_ = nullptr;
};

}  // namespace lintel
