// A camera's controls as the driver describes them (VIDIOC_QUERY_EXT_CTRL), as values that
// a panel can be generated from, and the saved settings that are re-applied on connect.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lintel::camera {

struct ControlInfo {
  enum class Type { kInteger, kBoolean, kMenu, kIntegerMenu, kButton, kInteger64, kString, kOther };
  uint32_t id = 0;
  std::string name;  // the driver's, e.g. "Gain"
  std::string key;   // name in lower case with underscores, e.g. "gain": the config key
  Type type = Type::kOther;
  int64_t minimum = 0, maximum = 0, step = 1, default_value = 0;
  int64_t value = 0;      // current value (not for buttons, strings or write-only controls)
  bool inactive = false;  // e.g. gain while auto gain is on
  bool read_only = false;
  bool write_only = false;  // buttons
  bool disabled = false;
  bool volatile_value = false;
  std::map<int64_t, std::string> menu;  // menu index -> label ("" never shown)
  uint32_t control_class = 0;           // V4L2_CTRL_ID2WHICH
};

const char* TypeName(ControlInfo::Type type);
// "gain", "white_balance_automatic", ... from the driver's display name.
std::string ControlKey(const std::string& name);

// A change the driver announced through V4L2_EVENT_CTRL.
struct ControlEvent {
  uint32_t id = 0;
  bool value_changed = false, flags_changed = false, range_changed = false;
  int64_t value = 0;
  bool inactive = false, read_only = false;
  int64_t minimum = 0, maximum = 0, step = 1;
};

// Saved camera settings: control key -> value, as in the config's "camera" section.
using CameraSettings = std::map<std::string, int64_t>;

// What re-applying saved settings did: one line per setting that could not be applied as
// saved (unknown control, out of the device's range and clamped, read-only, refused).
struct ApplyReport {
  int applied = 0;
  std::vector<std::string> messages;
};

// Plans how `saved` maps onto a device's `controls`: the value to set per control id, and
// the messages for the ones that differ. Pure, so it is tested without a device.
struct ApplyPlan {
  std::vector<std::pair<uint32_t, int64_t>> sets;  // in the order of `controls`
  std::vector<std::string> messages;
};
ApplyPlan PlanApply(const std::vector<ControlInfo>& controls, const CameraSettings& saved);

}  // namespace lintel::camera
