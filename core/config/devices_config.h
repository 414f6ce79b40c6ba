// The config's "devices" and "glove_patterns" sections: which serial ports and camera the
// chair uses (remembered by USB identity, not by /dev name), the safety limits, the camera's
// settings, and the user's own glove patterns.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_choice.h"
#include "core/devices/controller.h"
#include "core/protocol/glove_protocol.h"

namespace lintel::devices {

struct PortChoice {
  // "usb:VID:PID" or "usb:VID:PID:SERIAL" (hex ids, as lsusb prints them), or a device path
  // such as /dev/ttyACM0 or a simulator's DIR/controller.
  std::string port;
  int baud = 115200;
  bool operator==(const PortChoice&) const = default;
};

struct DevicesConfig {
  std::optional<PortChoice> controller, glove;
  std::optional<camera::CameraChoice> camera;
  SafetyLimits safety;
};

using GlovePatterns = std::map<std::string, protocol::GlovePattern>;

nlohmann::json DevicesToJson(const DevicesConfig& d);
// Reads the section over `*out`; returns one message per problem, each "devices.key: why".
std::vector<std::string> DevicesFromJson(const nlohmann::json& j, DevicesConfig* out);

nlohmann::json GlovePatternsToJson(const GlovePatterns& p);
std::vector<std::string> GlovePatternsFromJson(const nlohmann::json& j, GlovePatterns* out);

inline constexpr int kBaudRates[] = {9600, 19200, 38400, 57600, 115200, 230400};

}  // namespace lintel::devices
