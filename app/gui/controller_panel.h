// Manual control of the main controller: pan and tilt (position sliders and relative
// nudges), the laser with its remaining on-time, the emergency stop, the sonar ring and the
// gyroscope and accelerometer. Every control shows the exact bytes it sent. All commands go
// through the core Controller, so its clamps, rate limit and laser timer apply to the GUI.
#pragma once

#include <QWidget>

#include "app/devices/device_hub.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;

class QGridLayout;
class QGroupBox;
namespace lintel {

class PortPicker;
class SonarRing;

class ControllerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControllerPanel(DeviceHub* hub, QWidget* parent = nullptr);
  PortPicker* port_picker() { return picker_; }
  void Refresh();  // from the hub's state (called at the display rate)

 private:
  QGridLayout* BuildLaserRow();
  QPushButton* BuildStopButton();
  QGroupBox* BuildSensors();
  struct Axis {
    QSlider* slider = nullptr;
    QSpinBox* spin = nullptr;
    QLabel* reported = nullptr;
    QLabel* bytes = nullptr;
    int commanded = 0;  // deg: the last value the controller accepted
  };
  QWidget* MakeAxis(const QString& name, bool pan, Axis* axis);
  void Command(bool pan, int degrees);
  void Nudge(bool pan, int delta);
  void ShowRefusal(const QString& why);  // "" hides it

  DeviceHub* hub_;
  PortPicker* picker_ = nullptr;
  Axis pan_, tilt_;
  QPushButton* laser_ = nullptr;
  QProgressBar* laser_time_ = nullptr;
  QLabel* laser_state_ = nullptr;
  QLabel* laser_bytes_ = nullptr;
  SonarRing* ring_ = nullptr;
  QLabel* gyro_ = nullptr;
  QLabel* accel_ = nullptr;
  QLabel* counts_ = nullptr;
  QWidget* stopped_ = nullptr;  // the latched emergency stop, with Reset
  QLabel* refused_ = nullptr;   // why the last command was not sent
};

QString HexBytes(const protocol::Packet& p);  // "81 01 00 B4"

}  // namespace lintel
