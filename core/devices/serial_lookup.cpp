#include "core/devices/serial_lookup.h"

#include <filesystem>
#include <fstream>

namespace lintel::devices {

namespace fs = std::filesystem;

namespace {
std::string ReadLine(const fs::path& p) {
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  return s;
}
}  // namespace

std::optional<std::string> ResolveSerialPort(const std::string& port, std::string* error,
                                             const std::string& sys_root) {
  if (port.rfind("usb:", 0) != 0) {
    std::error_code ec;
    if (fs::exists(port, ec)) return port;
    *error = port + " is not present";
    return std::nullopt;
  }
  const std::string ids = port.substr(4);
  const std::string vid = ids.substr(0, 4), pid = ids.size() >= 9 ? ids.substr(5, 4) : "";
  const std::string serial = ids.size() > 10 ? ids.substr(10) : "";
  std::error_code ec;
  for (const auto& tty : fs::directory_iterator(fs::path(sys_root) / "class/tty", ec)) {
    fs::path dev = fs::canonical(tty.path() / "device", ec);
    if (ec) {
      ec.clear();
      continue;
    }
    // Up from the tty's device to the USB device that carries idVendor.
    for (fs::path p = dev; !p.empty() && p != p.root_path(); p = p.parent_path()) {
      if (!fs::exists(p / "idVendor", ec)) continue;
      if (ReadLine(p / "idVendor") == vid && ReadLine(p / "idProduct") == pid &&
          (serial.empty() || ReadLine(p / "serial") == serial))
        return "/dev/" + tty.path().filename().string();
      break;
    }
  }
  *error = "no device " + port + " is plugged in";
  return std::nullopt;
}

}  // namespace lintel::devices
