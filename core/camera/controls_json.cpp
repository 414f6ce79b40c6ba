#include "core/camera/controls_json.h"

#include <nlohmann/json.hpp>

#include "core/util/json_read.h"

namespace lintel::camera {

using nlohmann::json;

std::string ControlsToJson(const std::vector<ControlInfo>& controls) {
  json a = json::array();
  for (const auto& c : controls) {
    json menu = json::object();
    for (const auto& [i, label] : c.menu) menu[std::to_string(i)] = label;
    a.push_back({{"id", c.id},
                 {"name", c.name},
                 {"type", TypeName(c.type)},
                 {"min", c.minimum},
                 {"max", c.maximum},
                 {"step", c.step},
                 {"default", c.default_value},
                 {"value", c.value},
                 {"inactive", c.inactive},
                 {"read_only", c.read_only},
                 {"write_only", c.write_only},
                 {"disabled", c.disabled},
                 {"volatile", c.volatile_value},
                 {"menu", menu},
                 {"class", c.control_class}});
  }
  return a.dump();
}

std::vector<ControlInfo> ControlsFromJson(const std::string& text, std::string* error) {
  std::vector<ControlInfo> out;
  try {
    std::string why;
    const auto parsed = ParseJsonStrict(text, &why);
    if (!parsed) {
      *error = "camera controls JSON: " + why;
      return {};
    }
    for (const json& j : *parsed) {
      ControlInfo c;
      c.id = j.at("id").get<uint32_t>();
      c.name = j.at("name").get<std::string>();
      c.key = ControlKey(c.name);
      const std::string type = j.at("type").get<std::string>();
      for (auto t :
           {ControlInfo::Type::kInteger, ControlInfo::Type::kBoolean, ControlInfo::Type::kMenu,
            ControlInfo::Type::kIntegerMenu, ControlInfo::Type::kButton,
            ControlInfo::Type::kInteger64, ControlInfo::Type::kString, ControlInfo::Type::kOther})
        if (type == TypeName(t)) c.type = t;
      c.minimum = j.at("min").get<int64_t>();
      c.maximum = j.at("max").get<int64_t>();
      c.step = j.at("step").get<int64_t>();
      c.default_value = j.at("default").get<int64_t>();
      c.value = j.at("value").get<int64_t>();
      c.inactive = j.at("inactive").get<bool>();
      c.read_only = j.at("read_only").get<bool>();
      c.write_only = j.at("write_only").get<bool>();
      c.disabled = j.at("disabled").get<bool>();
      c.volatile_value = j.at("volatile").get<bool>();
      for (const auto& [k, v] : j.at("menu").items()) c.menu[std::stoll(k)] = v.get<std::string>();
      c.control_class = j.at("class").get<uint32_t>();
      out.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    *error = std::string("camera controls JSON: ") + ReadingError(e);
    return {};
  }
  return out;
}

}  // namespace lintel::camera
