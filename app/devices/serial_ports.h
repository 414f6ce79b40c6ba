// Serial ports as the port picker shows them (USB VID:PID, serial number, what the device
// calls itself) and how a remembered choice is found again after /dev names change.
#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "core/config/devices_config.h"

namespace lintel {

struct PortEntry {
  QString path;  // /dev/ttyACM0, or a simulator's DIR/controller
  std::optional<uint16_t> vid, pid;
  QString serial, description, manufacturer;
  QString Identity() const;  // "usb:2341:0043:SERIAL", or the path for a non-USB port
  QString Label() const;     // "ttyACM0  2341:0043  SN 7573...  Arduino Uno"
};

// The system's serial ports (Qt SerialPort's enumeration), then any `extra` paths that
// exist (pseudo-terminals are not enumerated by the system).
std::vector<PortEntry> ListPorts(const std::vector<QString>& extra = {});

struct PortResolution {
  QString path;     // "" if not present now
  QString message;  // why not, or a warning (two devices with the same VID:PID)
};
// Finds where a remembered port is now: by USB identity, or by path for other ports.
PortResolution ResolvePort(const QString& identity, const std::vector<PortEntry>& ports);

}  // namespace lintel
