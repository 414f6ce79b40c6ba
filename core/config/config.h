// The versioned JSON configuration file: load with precise errors, save atomically.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/devices_config.h"
#include "core/laser/laser_model.h"
#include "core/params/params.h"

namespace lintel {

inline constexpr int kConfigVersion = 1;

struct Config {
  DetectorParams detector;
  std::optional<LaserCalibration> calibration;  // the laser range finder's, once accepted
  devices::DevicesConfig devices;               // ports, camera, safety limits
  devices::GlovePatterns glove_patterns;        // the user's own, beside the built-in ones
};

// Result of loading: a config, or every problem found (each "file: key.path: message").
struct ConfigLoad {
  std::optional<Config> config;
  std::vector<std::string> errors;
};

// Parses JSON text. `origin` names the file in messages. Values not in the file keep the
// value of `base` (the preset the file is applied on top of, unless it names its own).
ConfigLoad ParseConfig(const std::string& text, const std::string& origin, const Config& base);
ConfigLoad LoadConfigFile(const std::string& path, const Config& base);

std::string ConfigToJson(const Config& config);
bool SaveConfigFile(const std::string& path, const Config& config, std::string* error);

// The "calibration" section of the config.
nlohmann::json CalibrationToJson(const LaserCalibration& c);
std::optional<LaserCalibration> CalibrationFromJson(const nlohmann::json& j, std::string* error);

// Applies one "key=value" override to `params`; false with *error set (params untouched).
bool ApplyOverride(const std::string& assignment, DetectorParams* params, std::string* error);

}  // namespace lintel
