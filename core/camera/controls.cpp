#include "core/camera/controls.h"

#include <algorithm>
#include <cctype>

namespace lintel::camera {

const char* TypeName(ControlInfo::Type type) {
  switch (type) {
    case ControlInfo::Type::kInteger:
      return "integer";
    case ControlInfo::Type::kBoolean:
      return "boolean";
    case ControlInfo::Type::kMenu:
      return "menu";
    case ControlInfo::Type::kIntegerMenu:
      return "integer menu";
    case ControlInfo::Type::kButton:
      return "button";
    case ControlInfo::Type::kInteger64:
      return "integer64";
    case ControlInfo::Type::kString:
      return "string";
    case ControlInfo::Type::kOther:
      return "other";
  }
  return "other";
}

std::string ControlKey(const std::string& name) {
  std::string key;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      key += char(std::tolower(static_cast<unsigned char>(c)));
    } else if (!key.empty() && key.back() != '_') {
      key += '_';
    }
  }
  while (!key.empty() && key.back() == '_') key.pop_back();
  return key;
}

namespace {
bool Settable(const ControlInfo& c) {
  using T = ControlInfo::Type;
  return (c.type == T::kInteger || c.type == T::kBoolean || c.type == T::kMenu ||
          c.type == T::kIntegerMenu || c.type == T::kInteger64) &&
         !c.read_only && !c.disabled;
}
}  // namespace

ApplyPlan PlanApply(const std::vector<ControlInfo>& controls, const CameraSettings& saved) {
  ApplyPlan plan;
  for (const auto& [key, value] : saved) {
    const auto it = std::find_if(controls.begin(), controls.end(),
                                 [&key = key](const ControlInfo& c) { return c.key == key; });
    if (it == controls.end()) {
      plan.messages.push_back("camera setting '" + key +
                              "': this camera has no such control; ignored");
      continue;
    }
    if (!Settable(*it)) {
      plan.messages.push_back("camera setting '" + key + "': the control is " +
                              (it->read_only ? "read-only" : "not settable") + "; ignored");
      continue;
    }
    int64_t v = std::clamp(value, it->minimum, it->maximum);
    if (it->step > 1) v = it->minimum + (v - it->minimum) / it->step * it->step;
    if ((it->type == ControlInfo::Type::kMenu || it->type == ControlInfo::Type::kIntegerMenu) &&
        !it->menu.count(v)) {
      plan.messages.push_back("camera setting '" + key + "' = " + std::to_string(value) +
                              ": not an entry of this camera's menu; left at " +
                              std::to_string(it->value));
      continue;
    }
    if (v != value) {
      plan.messages.push_back("camera setting '" + key + "' = " + std::to_string(value) +
                              " is outside this camera's range " + std::to_string(it->minimum) +
                              ".." + std::to_string(it->maximum) + " (step " +
                              std::to_string(it->step) + "); set to " + std::to_string(v));
    }
    plan.sets.emplace_back(it->id, v);
  }
  // Set in the device's own order, so auto controls (listed before their manual
  // counterparts by drivers) are switched off before the manual value is written.
  std::stable_sort(plan.sets.begin(), plan.sets.end(), [&](const auto& a, const auto& b) {
    auto pos = [&](uint32_t id) {
      return std::find_if(controls.begin(), controls.end(),
                          [&](const ControlInfo& c) { return c.id == id; }) -
             controls.begin();
    };
    return pos(a.first) < pos(b.first);
  });
  return plan;
}

}  // namespace lintel::camera
