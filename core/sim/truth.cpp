#include "core/sim/truth.h"

#include <cmath>

#include "core/util/json_read.h"

namespace lintel::sim {
namespace {

using nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double Get(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

json Floats(const std::vector<float>& v) {
  json a = json::array();
  for (float f : v) a.push_back(std::isfinite(f) ? json(f) : json(nullptr));
  return a;
}
std::vector<float> GetFloats(const json& a) {
  std::vector<float> v;
  for (const json& x : a) v.push_back(x.is_number() ? x.get<float>() : std::nanf(""));
  return v;
}
json Point(const cv::Point2d& p) { return json::array({Num(p.x), Num(p.y)}); }
cv::Point2d GetPoint(const json& j) { return {Get(j.at(0)), Get(j.at(1))}; }

const char* KindName(ObjectKind k) {
  return k == ObjectKind::kDoor ? "door" : k == ObjectKind::kJunction ? "junction" : "trap";
}

bool SameFloat(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }
bool SamePoint(const cv::Point2d& a, const cv::Point2d& b) {
  return SameFloat(a.x, b.x) && SameFloat(a.y, b.y);
}
bool SameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!SameFloat(a[i], b[i])) return false;
  return true;
}

}  // namespace

bool FrameTruth::operator==(const FrameTruth& o) const {
  if (frame != o.frame || objects.size() != o.objects.size()) return false;
  if (chair.time_s != o.chair.time_s || chair.x != o.chair.x || chair.z != o.chair.z ||
      chair.yaw_deg != o.chair.yaw_deg || chair.pitch_deg != o.chair.pitch_deg ||
      chair.roll_deg != o.chair.roll_deg || chair.speed != o.chair.speed)
    return false;
  if (rig.pan_deg != o.rig.pan_deg || rig.tilt_deg != o.rig.tilt_deg ||
      rig.laser_on != o.rig.laser_on)
    return false;
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectTruth &a = objects[i], &b = o.objects[i];
    if (a.kind != b.kind || a.index != b.index || a.label != b.label || a.type != b.type ||
        a.wall != b.wall || !SamePoint(a.left_bottom, b.left_bottom) ||
        !SamePoint(a.left_top, b.left_top) || !SamePoint(a.right_bottom, b.right_bottom) ||
        !SamePoint(a.right_top, b.right_top) || a.bbox != b.bbox ||
        a.visible_fraction != b.visible_fraction || a.distance_m != b.distance_m ||
        a.bearing_deg != b.bearing_deg || a.width_m != b.width_m)
      return false;
  }
  return SameFloats(laser.row, o.laser.row) && SameFloats(laser.z_m, o.laser.z_m) &&
         SameFloats(laser.x_m, o.laser.x_m);
}

json TruthToJson(const FrameTruth& t) {
  json objects = json::array();
  for (const ObjectTruth& o : t.objects) {
    objects.push_back({{"kind", KindName(o.kind)},
                       {"index", o.index},
                       {"label", o.label},
                       {"type", o.type},
                       {"wall", o.wall},
                       {"left_jamb", {Point(o.left_bottom), Point(o.left_top)}},
                       {"right_jamb", {Point(o.right_bottom), Point(o.right_top)}},
                       {"bbox", {o.bbox.x, o.bbox.y, o.bbox.width, o.bbox.height}},
                       {"visible_fraction", o.visible_fraction},
                       {"distance_m", o.distance_m},
                       {"bearing_deg", o.bearing_deg},
                       {"width_m", o.width_m}});
  }
  json j = {
      {"frame", t.frame},
      {"time_s", t.chair.time_s},
      {"chair",
       {{"x", t.chair.x},
        {"z", t.chair.z},
        {"yaw_deg", t.chair.yaw_deg},
        {"pitch_deg", t.chair.pitch_deg},
        {"roll_deg", t.chair.roll_deg},
        {"speed", t.chair.speed}}},
      {"rig",
       {{"pan_deg", t.rig.pan_deg}, {"tilt_deg", t.rig.tilt_deg}, {"laser_on", t.rig.laser_on}}},
      {"objects", objects}};
  if (!t.laser.row.empty())
    j["laser"] = {
        {"row", Floats(t.laser.row)}, {"z_m", Floats(t.laser.z_m)}, {"x_m", Floats(t.laser.x_m)}};
  return j;
}

std::optional<FrameTruth> TruthFromJson(const json& j, std::string* error) {
  try {
    FrameTruth t;
    t.frame = j.at("frame").get<int>();
    const json& c = j.at("chair");
    t.chair.time_s = j.at("time_s").get<double>();
    t.chair.x = c.at("x").get<double>();
    t.chair.z = c.at("z").get<double>();
    t.chair.yaw_deg = c.at("yaw_deg").get<double>();
    t.chair.pitch_deg = c.at("pitch_deg").get<double>();
    t.chair.roll_deg = c.at("roll_deg").get<double>();
    t.chair.speed = c.at("speed").get<double>();
    const json& r = j.at("rig");
    t.rig.pan_deg = r.at("pan_deg").get<double>();
    t.rig.tilt_deg = r.at("tilt_deg").get<double>();
    t.rig.laser_on = r.at("laser_on").get<bool>();
    for (const json& o : j.at("objects")) {
      ObjectTruth x;
      const std::string kind = o.at("kind").get<std::string>();
      if (kind == "door")
        x.kind = ObjectKind::kDoor;
      else if (kind == "junction")
        x.kind = ObjectKind::kJunction;
      else if (kind == "trap")
        x.kind = ObjectKind::kTrap;
      else
        throw std::runtime_error("unknown object kind \"" + kind + "\"");
      x.index = o.at("index").get<int>();
      x.label = o.at("label").get<std::string>();
      x.type = o.at("type").get<std::string>();
      x.wall = o.at("wall").get<std::string>();
      x.left_bottom = GetPoint(o.at("left_jamb").at(0));
      x.left_top = GetPoint(o.at("left_jamb").at(1));
      x.right_bottom = GetPoint(o.at("right_jamb").at(0));
      x.right_top = GetPoint(o.at("right_jamb").at(1));
      const json& b = o.at("bbox");
      x.bbox = cv::Rect2d(b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>(),
                          b.at(3).get<double>());
      x.visible_fraction = o.at("visible_fraction").get<double>();
      x.distance_m = o.at("distance_m").get<double>();
      x.bearing_deg = o.at("bearing_deg").get<double>();
      x.width_m = o.at("width_m").get<double>();
      t.objects.push_back(x);
    }
    if (j.contains("laser")) {
      t.laser.row = GetFloats(j["laser"].at("row"));
      t.laser.z_m = GetFloats(j["laser"].at("z_m"));
      t.laser.x_m = GetFloats(j["laser"].at("x_m"));
    }
    return t;
  } catch (const std::exception& e) {
    *error = std::string("not a ground-truth record: ") + ReadingError(e);
    return std::nullopt;
  }
}

}  // namespace lintel::sim
