// Where a remembered serial port is now, without Qt (the headless runner): a path as it is,
// or "usb:VID:PID[:SERIAL]" found through sysfs (/sys/class/tty/*/device's USB ancestors).
#pragma once

#include <optional>
#include <string>

namespace lintel::devices {

std::optional<std::string> ResolveSerialPort(const std::string& port, std::string* error,
                                             const std::string& sys_root = "/sys");

}  // namespace lintel::devices
