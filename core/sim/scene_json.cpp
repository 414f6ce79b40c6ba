// Scene JSON: one visitor per struct drives both reading (with validation) and writing, so
// the format, its ranges and its documentation cannot drift apart.
#include "core/sim/scene_json.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/util/edit_distance.h"
#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel::sim {
namespace {

using nlohmann::json;

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Reads or writes the fields of one JSON object. Reading checks type and range and reports
// unknown keys (with the closest known key) when the object is finished.
class Io {
 public:
  // `doc`: while writing, also collect one Markdown table row per field (the reference).
  Io(json* node, std::string path, std::vector<std::string>* errors, bool writing,
     std::vector<std::string>* doc = nullptr)
      : node_(node), path_(std::move(path)), errors_(errors), writing_(writing), doc_(doc) {}
  ~Io() {
    if (writing_ || !node_->is_object()) return;
    for (const auto& [key, value] : node_->items()) {
      if (known_.count(key)) continue;
      std::string best;
      size_t best_d = key.size() / 2 + 2;
      for (const std::string& k : known_) {
        const size_t d = EditDistance(key, k);
        if (d < best_d) best_d = d, best = k;
      }
      Error(key,
            "unknown key" + (best.empty() ? std::string() : " (did you mean '" + best + "'?)"));
    }
  }
  bool writing() const { return writing_; }
  std::vector<std::string>* doc() const { return doc_; }
  void Row(const char* key, const std::string& type, const std::string& range,
           const std::string& value) {
    if (doc_)
      doc_->push_back("| `" + Path(key) + "` | " + type + " | " + range + " | " + value + " |");
  }

  void Num(const char* key, double* v, double lo, double hi, const char* unit) {
    known_.insert(key);
    if (writing_) {
      (*node_)[key] = *v;
      if (!int_field_)
        Row(key, "number",
            Number(lo) + " to " + Number(hi) + (*unit ? std::string(" ") + unit : ""), Number(*v));
      return;
    }
    if (!node_->contains(key)) return;
    const json& j = (*node_)[key];
    if (!j.is_number()) return Error(key, std::string("expected a number, got ") + j.type_name());
    const double x = j.get<double>();
    if (!(x >= lo && x <= hi))
      return Error(key, Number(x) + " is outside [" + Number(lo) + ", " + Number(hi) + "]" +
                            (*unit ? std::string(" ") + unit : ""));
    *v = x;
  }
  void Int(const char* key, int* v, int lo, int hi) {
    double d = *v;
    known_.insert(key);
    if (!writing_ && node_->contains(key) && !(*node_)[key].is_number_integer())
      return Error(key, "expected an integer, got " + (*node_)[key].dump());
    int_field_ = true;
    Num(key, &d, lo, hi, "");
    int_field_ = false;
    if (writing_) {
      (*node_)[key] = *v;
      Row(key, "integer", std::to_string(lo) + " to " + std::to_string(hi), std::to_string(*v));
    }
    *v = static_cast<int>(d);
  }
  void Unsigned(const char* key, unsigned* v) {
    double d = *v;
    known_.insert(key);
    if (!writing_ && node_->contains(key) && !(*node_)[key].is_number_unsigned())
      return Error(key, "expected a non-negative integer, got " + (*node_)[key].dump());
    int_field_ = true;
    Num(key, &d, 0, 4294967295.0, "");
    int_field_ = false;
    if (writing_) {
      (*node_)[key] = *v;
      Row(key, "integer", "0 to 4294967295", std::to_string(*v));
    }
    *v = static_cast<unsigned>(d);
  }
  void Bool(const char* key, bool* v) {
    known_.insert(key);
    if (writing_) {
      (*node_)[key] = *v;
      Row(key, "boolean", "true, false", *v ? "true" : "false");
      return;
    }
    if (!node_->contains(key)) return;
    const json& j = (*node_)[key];
    if (!j.is_boolean()) return Error(key, std::string("expected true or false, got ") + j.dump());
    *v = j.get<bool>();
  }
  void Text(const char* key, std::string* v) {
    known_.insert(key);
    if (writing_) {
      (*node_)[key] = *v;
      Row(key, "string", "any", v->empty() ? "\"\"" : "\"" + *v + "\"");
      return;
    }
    if (!node_->contains(key)) return;
    const json& j = (*node_)[key];
    if (!j.is_string()) return Error(key, std::string("expected a string, got ") + j.type_name());
    *v = j.get<std::string>();
  }
  void Colour(const char* key, Rgb* v) {
    known_.insert(key);
    if (writing_) {
      (*node_)[key] = *v;
      Row(key, "colour", "[r, g, b], 0-255 each", json(*v).dump());
      return;
    }
    if (!node_->contains(key)) return;
    const json& j = (*node_)[key];
    bool ok = j.is_array() && j.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) ok = JsonInt(j[i], 0, 255).has_value();
    if (!ok) return Error(key, "expected [r, g, b] with integers 0-255, got " + j.dump());
    for (size_t i = 0; i < 3; ++i) (*v)[i] = j[i].get<int>();
  }
  template <typename E>
  void Enum(const char* key, E* v, std::initializer_list<std::pair<const char*, E>> names) {
    known_.insert(key);
    if (writing_) {
      std::string all, current;
      for (const auto& [n, e] : names) {
        if (e == *v) (*node_)[key] = n, current = n;
        all += (all.empty() ? "" : ", ") + std::string(n);
      }
      Row(key, "text", all, "\"" + current + "\"");
      return;
    }
    if (!node_->contains(key)) return;
    const json& j = (*node_)[key];
    std::string list;
    for (const auto& [n, e] : names) {
      if (j.is_string() && j.get<std::string>() == n) {
        *v = e;
        return;
      }
      list += std::string(list.empty() ? "" : ", ") + "\"" + n + "\"";
    }
    Error(key, "unknown value " + j.dump() + " (expected one of " + list + ")");
  }
  // A nested object: returns nullptr when absent or wrong (the error is recorded).
  json* Object(const char* key) {
    known_.insert(key);
    if (writing_) {
      (*node_)[key] = json::object();
      return &(*node_)[key];
    }
    if (!node_->contains(key)) return nullptr;
    json& j = (*node_)[key];
    if (!j.is_object()) {
      Error(key, std::string("expected an object, got ") + j.type_name());
      return nullptr;
    }
    return &j;
  }
  json* Array(const char* key) {
    known_.insert(key);
    if (writing_) {
      (*node_)[key] = json::array();
      return &(*node_)[key];
    }
    if (!node_->contains(key)) return nullptr;
    json& j = (*node_)[key];
    if (!j.is_array()) {
      Error(key, std::string("expected an array, got ") + j.type_name());
      return nullptr;
    }
    return &j;
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  void Error(const std::string& key, const std::string& message) {
    errors_->push_back(Path(key) + ": " + message);
  }
  std::vector<std::string>* errors() { return errors_; }

 private:
  json* node_;
  std::string path_;
  std::vector<std::string>* errors_;
  bool writing_;
  std::vector<std::string>* doc_;
  bool int_field_ = false;
  std::set<std::string> known_;
};

constexpr std::initializer_list<std::pair<const char*, Wall>> kWalls = {
    {"left", Wall::kLeft}, {"right", Wall::kRight}, {"end", Wall::kEnd}};

void Visit(Io& io, Doorway& d) {
  io.Enum("wall", &d.wall, kWalls);
  io.Num("at", &d.at, -50, 500, "m");
  io.Num("width", &d.width, 0.5, 2.5, "m");
  io.Num("height", &d.height, 1.5, 3.0, "m");
  io.Enum("kind", &d.kind,
          {{"single", DoorKind::kSingle},
           {"double", DoorKind::kDouble},
           {"elevator", DoorKind::kElevator}});
  io.Enum("leaf", &d.leaf,
          {{"closed", LeafState::kClosed}, {"open", LeafState::kOpen}, {"ajar", LeafState::kAjar}});
  io.Num("ajar_deg", &d.ajar_deg, 5, 85, "deg");
  io.Enum("hinge", &d.hinge, {{"near", HingeSide::kNear}, {"far", HingeSide::kFar}});
  io.Num("trim_width", &d.trim_width, 0, 0.3, "m");
  io.Num("trim_proud", &d.trim_proud, 0, 0.05, "m");
  io.Num("leaf_setback", &d.leaf_setback, 0.0, 0.3, "m");
  io.Num("room_depth", &d.room_depth, 1.0, 20.0, "m");
  io.Colour("leaf_colour", &d.leaf_colour);
  io.Colour("trim_colour", &d.trim_colour);
  io.Bool("handle", &d.handle);
}

void Visit(Io& io, Junction& j) {
  io.Enum("wall", &j.wall, {{"left", Wall::kLeft}, {"right", Wall::kRight}});
  io.Num("at", &j.at, -50, 500, "m");
  io.Num("width", &j.width, 0.8, 6.0, "m");
  io.Num("depth", &j.depth, 1.0, 50.0, "m");
}

void Visit(Io& io, Trap& t) {
  io.Enum("kind", &t.kind,
          {{"cabinet", TrapKind::kCabinet},
           {"painted_stripe", TrapKind::kPaintedStripe},
           {"painted_door", TrapKind::kPaintedDoor},
           {"bulletin_board", TrapKind::kBulletinBoard},
           {"store_door", TrapKind::kStoreDoor},
           {"glass_wall", TrapKind::kGlassWall}});
  io.Enum("wall", &t.wall, {{"left", Wall::kLeft}, {"right", Wall::kRight}});
  io.Num("at", &t.at, -50, 500, "m");
  io.Num("width", &t.width, 0.05, 20.0, "m");
  io.Num("height", &t.height, 0.2, 3.0, "m");
  io.Num("depth", &t.depth, 0.05, 1.5, "m");
  io.Num("bottom", &t.bottom, 0.0, 2.5, "m");
  io.Num("spacing", &t.spacing, 0.4, 4.0, "m");
  io.Num("x", &t.x, -20, 20, "m");
  io.Num("z", &t.z, -50, 500, "m");
  io.Num("yaw_deg", &t.yaw_deg, -180, 180, "deg");
  io.Colour("colour", &t.colour);
}

template <typename T>
void VisitList(Io& io, const char* key, std::vector<T>* items) {
  json* array = io.Array(key);
  if (!array) return;
  if (io.writing()) {
    if (io.doc()) {  // the reference documents one default item
      json node = json::object();
      T item;
      Io child(&node, io.Path(key) + "[]", io.errors(), true, io.doc());
      Visit(child, item);
      return;
    }
    for (T& item : *items) {
      json node = json::object();
      Io child(&node, "", io.errors(), true);
      Visit(child, item);
      array->push_back(node);
    }
    return;
  }
  items->clear();
  for (size_t i = 0; i < array->size(); ++i) {
    json& node = (*array)[i];
    const std::string path = io.Path(key) + "[" + std::to_string(i) + "]";
    if (!node.is_object()) {
      io.errors()->push_back(path + ": expected an object, got " + node.type_name());
      continue;
    }
    T item;
    {
      Io child(&node, path, io.errors(), false);
      Visit(child, item);
    }
    items->push_back(item);
  }
}

template <typename F>
void VisitObject(Io& io, const char* key, F&& visit) {
  json* node = io.Object(key);
  if (!node) return;
  Io child(node, io.Path(key), io.errors(), io.writing(), io.doc());
  visit(child);
}

void Visit(Io& io, Scene& s) {
  int version = kSceneVersion;
  io.Int("lintel_scene_version", &version, kSceneVersion, kSceneVersion);
  io.Text("name", &s.name);
  io.Text("description", &s.description);
  io.Unsigned("seed", &s.seed);
  VisitObject(io, "corridor", [&](Io& c) {
    Corridor& k = s.corridor;
    c.Num("width", &k.width, 1.0, 30.0, "m");
    c.Num("height", &k.height, 2.1, 6.0, "m");
    c.Num("length", &k.length, 3.0, 200.0, "m");
    c.Num("wall_thickness", &k.wall_thickness, 0.05, 0.5, "m");
    c.Colour("wall_colour", &k.wall_colour);
    c.Colour("ceiling_colour", &k.ceiling_colour);
    c.Colour("floor_colour", &k.floor_colour);
    c.Enum("floor", &k.floor,
           {{"tiles", FloorKind::kTiles},
            {"polished", FloorKind::kPolished},
            {"carpet", FloorKind::kCarpet}});
    c.Bool("end_wall", &k.end_wall);
    c.Num("window_width", &k.window_width, 0.0, 30.0, "m");
    c.Num("window_height", &k.window_height, 0.1, 6.0, "m");
    c.Num("window_bottom", &k.window_bottom, 0.0, 5.0, "m");
  });
  VisitObject(io, "lighting", [&](Io& c) {
    Lighting& l = s.lighting;
    c.Num("ambient", &l.ambient, 0.0, 1.0, "");
    c.Num("light_spacing", &l.light_spacing, 1.0, 20.0, "m");
    c.Num("light_power", &l.light_power, 0.0, 5.0, "");
    c.Num("room_light", &l.room_light, 0.0, 2.0, "");
    c.Num("specular_floor", &l.specular_floor, 0.0, 1.0, "");
    c.Num("exposure", &l.exposure, 0.1, 5.0, "");
    c.Num("floor_mirror", &l.floor_mirror, 0.0, 1.0, "");
  });
  VisitObject(io, "camera", [&](Io& c) {
    CameraModel& m = s.camera;
    c.Num("hfov_deg", &m.hfov_deg, 30.0, 120.0, "deg");
    c.Num("k1", &m.k1, -0.5, 0.5, "");
    c.Num("k2", &m.k2, -0.5, 0.5, "");
    c.Num("noise_sigma", &m.noise_sigma, 0.0, 30.0, "grey levels");
    c.Num("exposure_s", &m.exposure_s, 0.0005, 0.2, "s");
    c.Bool("motion_blur", &m.motion_blur);
    c.Int("jpeg_quality", &m.jpeg_quality, 0, 100);
    c.Num("fps", &m.fps, 1.0, 120.0, "Hz");
  });
  VisitObject(io, "rig", [&](Io& c) {
    Rig& r = s.rig;
    c.Num("laser_height", &r.laser_height, 0.2, 2.0, "m");
    c.Num("camera_above_laser", &r.camera_above_laser, 0.05, 1.0, "m");
    c.Num("laser_pitch_deg", &r.laser_pitch_deg, -10.0, 10.0, "deg");
    c.Num("laser_power", &r.laser_power, 0.0, 5.0, "");
    c.Num("pan_deg", &r.pan_deg, -180.0, 180.0, "deg");
    c.Num("tilt_deg", &r.tilt_deg, -90.0, 90.0, "deg");
  });
  VisitObject(io, "path", [&](Io& c) {
    Path& p = s.path;
    c.Num("start", &p.start, -50, 500, "m");
    c.Num("end", &p.end, -50, 500, "m");
    c.Num("x", &p.x, -15, 15, "m");
    c.Num("speed", &p.speed, 0.05, 3.0, "m/s");
    c.Num("wobble_pitch_deg", &p.wobble_pitch_deg, 0.0, 5.0, "deg");
    c.Num("wobble_roll_deg", &p.wobble_roll_deg, 0.0, 5.0, "deg");
    c.Num("wobble_hz", &p.wobble_hz, 0.0, 10.0, "Hz");
    c.Num("sway_deg", &p.sway_deg, 0.0, 45.0, "deg");
    c.Num("sway_hz", &p.sway_hz, 0.0, 5.0, "Hz");
    c.Num("hold_s", &p.hold_s, 0.0, 86400.0, "s");
  });
  VisitList(io, "doors", &s.doors);
  VisitList(io, "junctions", &s.junctions);
  VisitList(io, "traps", &s.traps);
}

// Geometry that parses but cannot be built: reported with the item's path.
void CheckGeometry(const Scene& s, std::vector<std::string>* errors) {
  const Corridor& c = s.corridor;
  auto along = [&](Wall w) { return w == Wall::kEnd ? c.width : c.length; };
  auto begin = [&](Wall w) { return w == Wall::kEnd ? -c.width / 2 : 0.0; };
  for (size_t i = 0; i < s.doors.size(); ++i) {
    const Doorway& d = s.doors[i];
    const std::string p = "doors[" + std::to_string(i) + "]";
    if (d.at - d.trim_width < begin(d.wall) ||
        d.at + d.width + d.trim_width > begin(d.wall) + along(d.wall))
      errors->push_back(p + ": the opening with its trim (" + Number(d.at) + " to " +
                        Number(d.at + d.width) + " m) does not fit on the " + ToString(d.wall) +
                        " wall");
    if (d.height + d.trim_width > c.height)
      errors->push_back(p + ".height: " + Number(d.height) +
                        " m with its trim is taller than the corridor (" + Number(c.height) +
                        " m)");
    if (d.leaf_setback >= c.wall_thickness)
      errors->push_back(p + ".leaf_setback: " + Number(d.leaf_setback) +
                        " m is not inside the wall (thickness " + Number(c.wall_thickness) + " m)");
  }
  // Openings on the same wall must not overlap.
  struct Span {
    Wall wall;
    double a, b;
    std::string what;
  };
  std::vector<Span> spans;
  for (size_t i = 0; i < s.doors.size(); ++i)
    spans.push_back({s.doors[i].wall, s.doors[i].at - s.doors[i].trim_width,
                     s.doors[i].at + s.doors[i].width + s.doors[i].trim_width,
                     "doors[" + std::to_string(i) + "]"});
  for (size_t i = 0; i < s.junctions.size(); ++i) {
    const Junction& j = s.junctions[i];
    spans.push_back({j.wall, j.at, j.at + j.width, "junctions[" + std::to_string(i) + "]"});
    if (j.at < 0 || j.at + j.width > c.length)
      errors->push_back("junctions[" + std::to_string(i) + "]: does not fit on the " +
                        ToString(j.wall) + " wall");
  }
  for (size_t i = 0; i < s.traps.size(); ++i) {
    const Trap& t = s.traps[i];
    if (t.kind == TrapKind::kStoreDoor) continue;
    spans.push_back({t.wall, t.at, t.at + t.width, "traps[" + std::to_string(i) + "]"});
    if (t.at < 0 || t.at + t.width > c.length)
      errors->push_back("traps[" + std::to_string(i) + "]: does not fit on the " +
                        ToString(t.wall) + " wall");
    if (t.bottom + t.height > c.height)
      errors->push_back("traps[" + std::to_string(i) +
                        "]: bottom + height exceeds the corridor height");
  }
  for (size_t i = 0; i < spans.size(); ++i)
    for (size_t j = i + 1; j < spans.size(); ++j)
      if (spans[i].wall == spans[j].wall && spans[i].a < spans[j].b && spans[j].a < spans[i].b)
        errors->push_back(spans[j].what + ": overlaps " + spans[i].what + " on the " +
                          ToString(spans[i].wall) + " wall");
  if (s.path.end <= s.path.start)
    errors->push_back("path.end: must be greater than path.start (" + Number(s.path.start) + ")");
  if (std::abs(s.path.x) > c.width / 2 - 0.35)
    errors->push_back("path.x: " + Number(s.path.x) + " m puts the chair into a wall");
}

}  // namespace

const char* ToString(Wall w) {
  return w == Wall::kLeft ? "left" : w == Wall::kRight ? "right" : "end";
}
const char* ToString(LeafState s) {
  return s == LeafState::kClosed ? "closed" : s == LeafState::kOpen ? "open" : "ajar";
}
const char* ToString(DoorKind k) {
  return k == DoorKind::kSingle ? "single" : k == DoorKind::kDouble ? "double" : "elevator";
}
const char* ToString(TrapKind k) {
  switch (k) {
    case TrapKind::kCabinet:
      return "cabinet";
    case TrapKind::kPaintedStripe:
      return "painted_stripe";
    case TrapKind::kPaintedDoor:
      return "painted_door";
    case TrapKind::kBulletinBoard:
      return "bulletin_board";
    case TrapKind::kStoreDoor:
      return "store_door";
    case TrapKind::kGlassWall:
      return "glass_wall";
  }
  return "?";
}

SceneLoad ParseScene(const std::string& text, const std::string& origin) {
  SceneLoad load;
  std::string parse_error;
  const std::optional<json> parsed = ParseJsonStrict(text, &parse_error);
  if (!parsed) {
    load.errors.push_back(origin + ": " + parse_error);
    return load;
  }
  json root = *parsed;
  if (!root.is_object()) {
    load.errors.push_back(origin + ": the top level must be an object");
    return load;
  }
  std::vector<std::string> errors;
  if (!root.contains("lintel_scene_version"))
    errors.push_back("lintel_scene_version: missing (this program reads version " +
                     std::to_string(kSceneVersion) + ")");
  Scene scene;
  {
    Io io(&root, "", &errors, false);
    Visit(io, scene);
  }
  if (errors.empty()) CheckGeometry(scene, &errors);
  for (const std::string& e : errors) load.errors.push_back(origin + ": " + e);
  if (load.errors.empty()) load.scene = scene;
  return load;
}

SceneLoad LoadSceneFile(const std::string& path) {
  std::string text, error;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, &error, "scene file")) {
    SceneLoad load;
    load.errors.push_back(error);
    return load;
  }
  return ParseScene(text, path);
}

std::string SceneToJson(const Scene& scene) {
  json root = json::object();
  std::vector<std::string> unused;
  Scene copy = scene;
  {
    Io io(&root, "", &unused, true);
    Visit(io, copy);
  }
  return JsonText(root, 2) + "\n";
}

std::string SceneDocs() {
  std::vector<std::string> rows, unused;
  json root = json::object();
  Scene defaults;
  {
    Io io(&root, "", &unused, true, &rows);
    Visit(io, defaults);
  }
  std::string md =
      "# Scene files for the synthetic world\n\n"
      "<!-- Generated by `lintel --scene-docs`; a test keeps this file equal to its output. -->\n\n"
      "A `sim:` source renders a scene: `sim:NAME` for a built-in one, `sim:path/to/scene.json` "
      "for your own. `lintel --dump-scene NAME` prints a built-in scene as JSON to start from. "
      "Every key is optional except `lintel_scene_version`; what is left out keeps the default "
      "below. A scene that is wrong is refused with every problem and where it is "
      "(`doors[1].width: 3.5 is outside [0.5, 2.5] m`, unknown keys with a suggestion).\n\n"
      "World frame: x to the right of the corridor's axis, y up from the floor, z along the "
      "corridor from its start; metres, degrees, colours RGB. `at` places an item along its "
      "wall: z of its near edge on the left and right walls, x of its left edge on the end "
      "wall. The camera is a 640x480 web camera with a 60 degree horizontal field of view "
      "(fx = fy = 554.26 px, principal point at the image centre), 0.305 m (12 in) above the "
      "laser on the pan/tilt unit; the laser sheet is the unit's horizontal plane and the "
      "camera is pitched `rig.laser_pitch_deg` down from it, so a flat wall Z metres ahead "
      "puts the stripe on row v = cy + fy tan(atan(0.305 / Z) - pitch).\n\n"
      "## Built-in scenes\n\n| name | what it shows |\n|---|---|\n";
  for (const std::string& name : BuiltinSceneNames())
    md += "| `" + name + "` | " + BuiltinScene(name)->description + " |\n";
  md +=
      "\n![Every built-in scene: laser off, laser on, candidates over ground "
      "truth](images/sim-scenes.jpg)\n\n"
      "Regenerate the contact sheet with `lintel --no-gui sheet --out "
      "docs/images/sim-scenes.jpg`.\n\n"
      "## Keys\n\n| key | type | allowed | default |\n|---|---|---|---|\n";
  for (const std::string& row : rows) md += row + "\n";
  return md;
}

SceneLoad ResolveScene(const std::string& name_or_path) {
  if (auto scene = BuiltinScene(name_or_path)) return {scene, {}};
  if (name_or_path.find('/') == std::string::npos &&
      name_or_path.find(".json") == std::string::npos) {
    std::string names;
    for (const std::string& n : BuiltinSceneNames()) names += (names.empty() ? "" : ", ") + n;
    return {std::nullopt,
            {"sim:" + name_or_path + ": no such built-in scene (built-in: " + names +
             "; or give a path to a scene .json file)"}};
  }
  return LoadSceneFile(name_or_path);
}

}  // namespace lintel::sim
