// JSON config: {"lintel_config_version": 1, "preset": "...", "params": {"group": {...}}}.
#include "core/config/config.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/detect/door_model.h"
#include "core/params/param_table.h"
#include "core/util/angles.h"
#include "core/util/atomic_file.h"
#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel {
namespace {

using nlohmann::json;

std::string TypeName(const json& value) { return value.type_name(); }

// Reads one parameter value from JSON, checking its type and range.
std::optional<double> ReadValue(const ParamSpec& spec, const json& value, std::string* error) {
  switch (spec.type) {
    case ParamType::kBool:
      if (!value.is_boolean()) {
        *error = "expected a boolean, got " + TypeName(value);
        return std::nullopt;
      }
      return value.get<bool>() ? 1.0 : 0.0;
    case ParamType::kEnum:
      if (!value.is_string()) {
        *error = "expected a string, got " + TypeName(value);
        return std::nullopt;
      }
      return spec.Parse(value.get<std::string>(), error);
    case ParamType::kInt:
      if (!value.is_number_integer()) {
        *error = "expected an integer, got " + (value.is_number() ? value.dump() : TypeName(value));
        return std::nullopt;
      }
      return spec.Parse(std::to_string(value.get<long long>()), error);
    case ParamType::kDouble: {
      if (!value.is_number()) {
        *error = "expected a number, got " + TypeName(value);
        return std::nullopt;
      }
      std::ostringstream text;
      text.precision(17);
      text << value.get<double>();
      return spec.Parse(text.str(), error);
    }
  }
  return std::nullopt;
}

}  // namespace

json CalibrationToJson(const LaserCalibration& c) {
  json samples = json::array();
  for (const auto& s : c.samples)
    samples.push_back({{"distance_m", s.distance_m}, {"row", s.row}, {"columns", s.columns}});
  return {{"date", c.date},
          {"model",
           {{"fx", c.model.fx},
            {"fy", c.model.fy},
            {"cx", c.model.cx},
            {"cy", c.model.cy},
            {"theta_deg", RadToDeg(c.model.theta)},
            {"baseline_m", c.model.baseline}}},
          {"covariance_fy_cy_theta", c.covariance},
          {"rms_px", c.rms_px},
          {"loo_rms_mm", c.loo_rms_mm},
          {"samples", samples}};
}

std::optional<LaserCalibration> CalibrationFromJson(const json& j, std::string* error) {
  try {
    LaserCalibration c;
    c.date = j.value("date", "");
    const json& m = j.at("model");
    c.model.fx = m.at("fx").get<double>();
    c.model.fy = m.at("fy").get<double>();
    c.model.cx = m.at("cx").get<double>();
    c.model.cy = m.at("cy").get<double>();
    c.model.theta = DegToRad(m.at("theta_deg").get<double>());
    c.model.baseline = m.at("baseline_m").get<double>();
    const json& cov = j.at("covariance_fy_cy_theta");
    if (!cov.is_array() || cov.size() != 9)
      throw std::runtime_error("covariance_fy_cy_theta: expected 9 numbers");
    for (size_t i = 0; i < 9; ++i) c.covariance[i] = cov[i].get<double>();
    c.rms_px = j.value("rms_px", 0.0);
    c.loo_rms_mm = j.value("loo_rms_mm", 0.0);
    for (const json& s : j.value("samples", json::array()))
      c.samples.push_back(
          {s.at("distance_m").get<double>(), s.at("row").get<double>(), s.value("columns", 0)});
    if (!(c.model.fy > 0 && c.model.fx > 0 && c.model.baseline > 0))
      throw std::runtime_error("model: fx, fy and baseline_m must be positive");
    return c;
  } catch (const std::exception& e) {
    *error = ReadingError(e);
    return std::nullopt;
  }
}

ConfigLoad ParseConfig(const std::string& text, const std::string& origin, const Config& base) {
  ConfigLoad load;
  auto problem = [&](const std::string& path, const std::string& message) {
    load.errors.push_back(origin + ": " + path + (path.empty() ? "" : ": ") + message);
  };
  std::string parse_error;
  const std::optional<json> parsed = ParseJsonStrict(text, &parse_error);
  if (!parsed) {
    problem("", parse_error);
    return load;
  }
  json root = *parsed;
  if (!root.is_object()) {
    problem("", "the top level must be an object, got " + TypeName(root));
    return load;
  }

  Config config = base;
  if (!root.contains("lintel_config_version")) {
    problem("lintel_config_version",
            "missing (this program writes version " + std::to_string(kConfigVersion) + ")");
  } else if (!root["lintel_config_version"].is_number_integer() ||
             root["lintel_config_version"].get<long long>() != kConfigVersion) {
    problem("lintel_config_version", "unsupported version " + root["lintel_config_version"].dump() +
                                         " (this program reads version " +
                                         std::to_string(kConfigVersion) + ")");
  }
  if (root.contains("preset")) {
    const json& preset = root["preset"];
    const auto p = preset.is_string() ? PresetFromString(preset.get<std::string>()) : std::nullopt;
    if (!p) {
      problem("preset",
              "unknown preset " + preset.dump() + " (expected \"default\" or \"thesis\")");
    } else {
      config.detector = MakePreset(*p);
    }
  }
  for (const auto& [key, value] : root.items()) {
    if (key == "lintel_config_version" || key == "preset" || key == "params" ||
        key == "calibration" || key == "devices" || key == "glove_patterns" || key == "door_model")
      continue;
    problem(key, "unknown key" + (key == "param" ? std::string(" (did you mean 'params'?)") : ""));
  }
  if (root.contains("params")) {
    const json& groups = root["params"];
    if (!groups.is_object()) {
      problem("params", "expected an object, got " + TypeName(groups));
    } else {
      for (const auto& [group, fields] : groups.items()) {
        const std::string group_path = "params." + group;
        if (!fields.is_object()) {
          problem(group_path, "expected an object of parameters, got " + TypeName(fields));
          continue;
        }
        for (const auto& [name, value] : fields.items()) {
          const std::string key = group + "." + name;
          const ParamSpec* spec = FindParam(key);
          if (!spec) {
            const std::string suggestion = SuggestKey(key);
            problem(
                "params." + key,
                "unknown parameter" +
                    (suggestion.empty() ? std::string() : " (did you mean '" + suggestion + "'?)"));
            continue;
          }
          std::string error;
          const auto v = ReadValue(*spec, value, &error);
          if (!v) {
            problem("params." + key, error);
            continue;
          }
          spec->set(config.detector, *v);
        }
      }
    }
  }
  if (root.contains("door_model")) {
    // The trained candidate scorer, carried inside the config so the chair gets one file.
    std::string error;
    auto m = DoorModel::FromJsonValue(root["door_model"], &error);
    if (!m)
      problem("door_model", error);
    else
      config.detector.score.model = std::make_shared<const DoorModel>(std::move(*m));
  }
  if (root.contains("calibration")) {
    std::string error;
    auto c = CalibrationFromJson(root["calibration"], &error);
    if (!c)
      problem("calibration", error);
    else
      config.calibration = *c;
  }
  if (root.contains("devices")) {
    for (const std::string& m : devices::DevicesFromJson(root["devices"], &config.devices))
      load.errors.push_back(origin + ": " + m);
  }
  if (root.contains("glove_patterns")) {
    for (const std::string& m :
         devices::GlovePatternsFromJson(root["glove_patterns"], &config.glove_patterns))
      load.errors.push_back(origin + ": " + m);
  }
  for (const std::string& message : Validate(config.detector)) problem("params", message);
  if (load.errors.empty()) load.config = config;
  return load;
}

ConfigLoad LoadConfigFile(const std::string& path, const Config& base) {
  std::string text, error;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, &error)) {
    ConfigLoad load;
    load.errors.push_back(error);
    return load;
  }
  return ParseConfig(text, path, base);
}

std::string ConfigToJson(const Config& config) {
  json params = json::object();
  for (const ParamSpec& spec : ParamTable()) {
    const std::string group(spec.Group());
    const std::string name(spec.key.substr(group.size() + 1));
    const double v = spec.get(config.detector);
    switch (spec.type) {
      case ParamType::kBool:
        params[group][name] = v != 0;
        break;
      case ParamType::kEnum:
        params[group][name] = spec.Format(v);
        break;
      case ParamType::kInt:
        params[group][name] = static_cast<long long>(v);
        break;
      case ParamType::kDouble:
        params[group][name] = v;
        break;
    }
  }
  json root = {{"lintel_config_version", kConfigVersion}, {"params", params}};
  if (config.calibration) root["calibration"] = CalibrationToJson(*config.calibration);
  if (config.detector.score.model) root["door_model"] = config.detector.score.model->ToJsonValue();
  root["devices"] = devices::DevicesToJson(config.devices);
  if (!config.glove_patterns.empty())
    root["glove_patterns"] = devices::GlovePatternsToJson(config.glove_patterns);
  return JsonText(root, 2) + "\n";
}

bool SaveConfigFile(const std::string& path, const Config& config, std::string* error) {
  return WriteFileAtomically(path, ConfigToJson(config), error);
}

bool ApplyOverride(const std::string& assignment, DetectorParams* params, std::string* error) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    *error = "--set " + assignment + ": expected key=value";
    return false;
  }
  const std::string key = assignment.substr(0, eq);
  const ParamSpec* spec = FindParam(key);
  if (!spec) {
    const std::string suggestion = SuggestKey(key);
    *error = "--set " + key + ": unknown parameter" +
             (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)");
    return false;
  }
  std::string message;
  const auto v = spec->Parse(assignment.substr(eq + 1), &message);
  if (!v) {
    *error = "--set " + key + ": " + message;
    return false;
  }
  DetectorParams candidate = *params;
  spec->set(candidate, *v);
  const auto problems = Validate(candidate);
  if (!problems.empty()) {
    *error = "--set " + key + ": " + problems.front();
    return false;
  }
  *params = candidate;
  return true;
}

}  // namespace lintel
