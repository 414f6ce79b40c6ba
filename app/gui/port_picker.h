// Picks a serial port by what it is (USB VID:PID and serial number), not by its /dev name,
// with baud rate, Connect/Disconnect and the link's status.
#pragma once

#include <QWidget>

#include "app/devices/device_hub.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace lintel {

class PortPicker : public QWidget {
  Q_OBJECT
 public:
  PortPicker(DeviceHub* hub, bool controller, QWidget* parent = nullptr);
  void Refresh();                                     // re-lists the ports, keeping the selection
  void SetChoice(const devices::PortChoice& choice);  // selects (adding it if absent)
  devices::PortChoice choice() const;
  void UpdateStatus();

 signals:
  void connectRequested(const devices::PortChoice& choice);
  void disconnectRequested();

 private:
  DeviceHub* hub_;
  bool controller_;
  QComboBox* port_ = nullptr;
  QComboBox* baud_ = nullptr;
  QPushButton* connect_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace lintel
