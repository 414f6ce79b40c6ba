// A camera's control list as JSON: how the vivid VM test hands the driver's real list to
// the host (tests/fixtures/vivid_controls.json), so the controls panel is tested against it.
#pragma once

#include <string>
#include <vector>

#include "core/camera/controls.h"

namespace lintel::camera {

std::string ControlsToJson(const std::vector<ControlInfo>& controls);  // one line
// Empty with *error on malformed text.
std::vector<ControlInfo> ControlsFromJson(const std::string& text, std::string* error);

}  // namespace lintel::camera
