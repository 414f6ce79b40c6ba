#include "core/config/devices_config.h"

#include <algorithm>

#include "core/util/json_read.h"

namespace lintel::devices {

using nlohmann::json;

namespace {

// Reads an object's keys with one message per unknown key or wrong type.
class Reader {
 public:
  Reader(const json& j, std::string path, std::vector<std::string>* errors)
      : j_(j), path_(std::move(path)), errors_(errors) {
    if (!j_.is_object()) Problem("", "expected an object");
  }
  void Known(std::initializer_list<const char*> keys) {
    if (!j_.is_object()) return;
    for (const auto& item : j_.items()) {
      // A copy, not a structured binding: clang 14 cannot capture those.
      const std::string k = item.key();  // NOLINT(performance-unnecessary-copy-initialization)
      if (std::none_of(keys.begin(), keys.end(), [&](const char* n) { return k == n; }))
        Problem(k, "unknown key");
    }
  }
  template <typename T>
  void Get(const char* key, T* out) {
    if (!j_.is_object() || !j_.contains(key)) return;
    const json& v = j_[key];
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) return Problem(key, "expected true or false");
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) return Problem(key, "expected an integer");
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!v.is_number()) return Problem(key, "expected a number");
    } else {
      if (!v.is_string()) return Problem(key, "expected a string");
    }
    *out = v.get<T>();
  }
  void Problem(const std::string& key, const std::string& why) {
    errors_->push_back(path_ + (key.empty() ? "" : "." + key) + ": " + why);
  }
  const json& j() const { return j_; }

 private:
  const json& j_;
  std::string path_;
  std::vector<std::string>* errors_;
};

std::optional<PortChoice> ReadPort(const json& j, const std::string& path,
                                   std::vector<std::string>* errors) {
  Reader r(j, path, errors);
  r.Known({"port", "baud"});
  PortChoice p;
  r.Get("port", &p.port);
  r.Get("baud", &p.baud);
  if (p.port.empty()) r.Problem("port", "missing (a device path or usb:VID:PID[:SERIAL])");
  if (std::find(std::begin(kBaudRates), std::end(kBaudRates), p.baud) == std::end(kBaudRates))
    r.Problem("baud",
              std::to_string(p.baud) + " is not one of 9600, 19200, 38400, 57600, 115200, 230400");
  if (p.port.rfind("usb:", 0) == 0) {
    const std::string ids = p.port.substr(4);
    const bool ok = ids.size() >= 9 && ids[4] == ':' &&
                    std::all_of(ids.begin(), ids.begin() + 4, ::isxdigit) &&
                    std::all_of(ids.begin() + 5, ids.begin() + 9, ::isxdigit) &&
                    (ids.size() == 9 || ids[9] == ':');
    if (!ok)
      r.Problem("port",
                "'" + p.port + "' is not usb:VID:PID or usb:VID:PID:SERIAL (4 hex digits each)");
  }
  return p;
}

json PortToJson(const PortChoice& p) { return {{"port", p.port}, {"baud", p.baud}}; }

}  // namespace

json DevicesToJson(const DevicesConfig& d) {
  json j = json::object();
  if (d.controller) j["controller"] = PortToJson(*d.controller);
  if (d.glove) j["glove"] = PortToJson(*d.glove);
  if (d.camera) {
    j["camera"] = {{"device", d.camera->device},
                   {"format", d.camera->format},
                   {"fps", d.camera->fps},
                   {"lock_exposure", d.camera->lock_exposure},
                   {"controls", d.camera->controls}};
  }
  j["safety"] = {{"laser_max_on_s", d.safety.laser_max_on_s},
                 {"laser_lease_ms", std::lround(d.safety.laser_lease_s * 1000)},
                 {"pan_min", d.safety.pan_min},
                 {"pan_max", d.safety.pan_max},
                 {"tilt_min", d.safety.tilt_min},
                 {"tilt_max", d.safety.tilt_max},
                 {"servo_interval_s", d.safety.servo_interval_s}};
  return j;
}

std::vector<std::string> DevicesFromJson(const json& j, DevicesConfig* out) {
  std::vector<std::string> errors;
  Reader r(j, "devices", &errors);
  r.Known({"controller", "glove", "camera", "safety"});
  if (!j.is_object()) return errors;
  DevicesConfig d = *out;
  if (j.contains("controller"))
    d.controller = ReadPort(j["controller"], "devices.controller", &errors);
  if (j.contains("glove")) d.glove = ReadPort(j["glove"], "devices.glove", &errors);
  if (j.contains("camera")) {
    Reader c(j["camera"], "devices.camera", &errors);
    c.Known({"device", "format", "fps", "lock_exposure", "controls"});
    camera::CameraChoice cam;
    c.Get("device", &cam.device);
    c.Get("format", &cam.format);
    c.Get("fps", &cam.fps);
    c.Get("lock_exposure", &cam.lock_exposure);
    if (cam.format != "YUYV" && cam.format != "MJPG")
      c.Problem("format", "'" + cam.format + "' is not YUYV or MJPG");
    if (cam.fps != 15 && cam.fps != 30)
      c.Problem("fps", std::to_string(cam.fps) + " is not 15 or 30");
    if (c.j().is_object() && c.j().contains("controls")) {
      const json& ctl = c.j()["controls"];
      if (!ctl.is_object()) {
        c.Problem("controls", "expected an object of control name: integer");
      } else {
        for (const auto& [k, v] : ctl.items()) {
          if (!v.is_number_integer() && !v.is_boolean())
            c.Problem("controls." + k, "expected an integer");
          else
            cam.controls[k] = v.is_boolean() ? int64_t(v.get<bool>()) : v.get<int64_t>();
        }
      }
    }
    d.camera = cam;
  }
  if (j.contains("safety")) {
    Reader s(j["safety"], "devices.safety", &errors);
    s.Known({"laser_max_on_s", "laser_lease_ms", "pan_min", "pan_max", "tilt_min", "tilt_max",
             "servo_interval_s"});
    SafetyLimits& l = d.safety;
    s.Get("laser_max_on_s", &l.laser_max_on_s);
    double lease_ms = l.laser_lease_s * 1000;
    s.Get("laser_lease_ms", &lease_ms);
    l.laser_lease_s = lease_ms / 1000;
    // The protocol's range; and the host renews at a third of it, so it must fit its 5-10 ms tick.
    if (!(lease_ms >= protocol::kLeaseMinMs && lease_ms <= protocol::kLeaseMaxMs))
      s.Problem("laser_lease_ms", std::to_string(lease_ms) + " ms is outside [50, 2000]");
    s.Get("pan_min", &l.pan_min);
    s.Get("pan_max", &l.pan_max);
    s.Get("tilt_min", &l.tilt_min);
    s.Get("tilt_max", &l.tilt_max);
    s.Get("servo_interval_s", &l.servo_interval_s);
    // The laser runs intermittently; 10 s is the longest a verification could need.
    if (!(l.laser_max_on_s > 0 && l.laser_max_on_s <= 10))
      s.Problem("laser_max_on_s", std::to_string(l.laser_max_on_s) + " s is outside (0, 10]");
    if (!(0 <= l.pan_min && l.pan_min < l.pan_max && l.pan_max <= 360))
      s.Problem("pan_min", "pan limits " + std::to_string(l.pan_min) + ".." +
                               std::to_string(l.pan_max) + " must satisfy 0 <= min < max <= 360");
    if (!(0 <= l.tilt_min && l.tilt_min < l.tilt_max && l.tilt_max <= 180))
      s.Problem("tilt_min", "tilt limits " + std::to_string(l.tilt_min) + ".." +
                                std::to_string(l.tilt_max) + " must satisfy 0 <= min < max <= 180");
    if (!(l.servo_interval_s >= 0.01 && l.servo_interval_s <= 1))
      s.Problem("servo_interval_s", std::to_string(l.servo_interval_s) + " s is outside [0.01, 1]");
  }
  if (errors.empty()) *out = d;
  return errors;
}

json GlovePatternsToJson(const GlovePatterns& patterns) {
  json j = json::object();
  for (const auto& [name, p] : patterns) {
    json frames = json::array();
    for (const auto& f : p.frames)
      frames.push_back({{"ms", f.duration_ms}, {"tactors", f.intensity}});
    j[name] = {{"repeats", p.repeats}, {"frames", frames}};
  }
  return j;
}

std::vector<std::string> GlovePatternsFromJson(const json& j, GlovePatterns* out) {
  std::vector<std::string> errors;
  if (!j.is_object()) return {"glove_patterns: expected an object of name: pattern"};
  GlovePatterns result;
  for (const auto& [name, pj] : j.items()) {
    const std::string path = "glove_patterns." + name;
    Reader r(pj, path, &errors);
    r.Known({"repeats", "frames"});
    protocol::GlovePattern p;
    r.Get("repeats", &p.repeats);
    if (!pj.is_object() || !pj.contains("frames") || !pj["frames"].is_array()) {
      r.Problem("frames",
                "missing (a list of {\"ms\": duration, \"tactors\": [9 intensities 0-255]})");
      continue;
    }
    for (size_t i = 0; i < pj["frames"].size(); ++i) {
      const json& fj = pj["frames"][i];
      const std::string fpath = path + ".frames[" + std::to_string(i) + "]";
      Reader fr(fj, fpath, &errors);
      fr.Known({"ms", "tactors"});
      protocol::GloveFrame f;
      fr.Get("ms", &f.duration_ms);
      if (!fj.is_object() || !fj.contains("tactors") || !fj["tactors"].is_array() ||
          fj["tactors"].size() != protocol::kTactors) {
        fr.Problem("tactors", "expected 9 intensities 0-255");
        continue;
      }
      for (size_t t = 0; t < size_t(protocol::kTactors); ++t) {
        const json& v = fj["tactors"][t];
        if (!JsonInt(v, 0, 255)) {
          fr.Problem("tactors[" + std::to_string(t) + "]", v.dump() + " is not an intensity 0-255");
          continue;
        }
        f.intensity[t] = uint8_t(v.get<int>());
      }
      p.frames.push_back(f);
    }
    if (auto problem = protocol::PatternProblem(p)) r.Problem("", *problem);
    result[name] = p;
  }
  if (errors.empty()) *out = result;
  return errors;
}

}  // namespace lintel::devices
