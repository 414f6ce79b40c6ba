// The built-in scenes: an everyday corridor (the embedded default), door variants, and one
// scene per trap the thesis names. Each trap scene ends with one real door for contrast.
#include <functional>
#include <map>

#include "core/sim/scene_json.h"

namespace lintel::sim {
namespace {

Doorway Door(Wall wall, double at, LeafState leaf = LeafState::kClosed, double width = 0.91) {
  Doorway d;
  d.wall = wall;
  d.at = at;
  d.leaf = leaf;
  d.width = width;
  return d;
}

Scene Base(const char* name, const char* description, unsigned seed) {
  Scene s;
  s.name = name;
  s.description = description;
  s.seed = seed;
  return s;
}

Scene Corridor() {
  Scene s = Base("corridor",
                 "An office corridor: single doors closed, open and ajar on both sides, a double "
                 "door, a side corridor and an elevator.",
                 11);
  s.doors.push_back(Door(Wall::kLeft, 3.0));
  s.doors.push_back(Door(Wall::kRight, 5.0, LeafState::kOpen));
  Doorway ajar = Door(Wall::kLeft, 7.5, LeafState::kAjar);
  ajar.ajar_deg = 35;
  ajar.leaf_colour = {120, 130, 150};
  s.doors.push_back(ajar);
  Doorway dbl = Door(Wall::kRight, 10.0, LeafState::kClosed, 1.63);
  dbl.kind = DoorKind::kDouble;
  s.doors.push_back(dbl);
  Doorway painted = Door(Wall::kLeft, 12.5);
  painted.leaf_colour = {200, 196, 184};  // a leaf painted nearly like the wall
  s.doors.push_back(painted);
  s.junctions.push_back({Wall::kRight, 15.0, 2.0, 6.0});
  Doorway wide = Door(Wall::kLeft, 17.5, LeafState::kAjar, 1.07);
  wide.ajar_deg = 60;
  wide.hinge = HingeSide::kNear;
  s.doors.push_back(wide);
  Doorway lift = Door(Wall::kRight, 20.0, LeafState::kClosed, 1.07);
  lift.kind = DoorKind::kElevator;
  lift.height = 2.13;
  s.doors.push_back(lift);
  s.doors.push_back(Door(Wall::kLeft, 22.5, LeafState::kOpen));
  s.path.end = 23.5;
  return s;
}

Scene DoubleDoors() {
  Scene s = Base("double_doors", "Double doors closed, open and one leaf ajar.", 12);
  for (int i = 0; i < 3; ++i) {
    Doorway d = Door(i % 2 ? Wall::kRight : Wall::kLeft, 3.0 + 4.0 * i,
                     i == 0   ? LeafState::kClosed
                     : i == 1 ? LeafState::kOpen
                              : LeafState::kAjar,
                     1.63);
    d.kind = DoorKind::kDouble;
    d.leaf_colour = i == 1 ? Rgb{90, 70, 50} : Rgb{160, 110, 70};
    s.doors.push_back(d);
  }
  s.path.end = 13.0;
  s.corridor.length = 20;
  return s;
}

Scene Elevator() {
  Scene s = Base("elevator",
                 "A lift lobby: steel elevator doors closed and open, facing each other.", 13);
  s.corridor.width = 3.0;
  for (int i = 0; i < 4; ++i) {
    Doorway d = Door(i % 2 ? Wall::kRight : Wall::kLeft, 3.0 + 2.5 * i,
                     i < 2 ? LeafState::kClosed : LeafState::kOpen, 1.07);
    d.kind = DoorKind::kElevator;
    d.height = 2.13;
    d.trim_width = 0.10;
    d.room_depth = 1.6;
    s.doors.push_back(d);
  }
  s.path.end = 11.0;
  s.corridor.length = 18;
  return s;
}

Scene Junction() {
  Scene s = Base("junction",
                 "A crossing of corridors, a corner where the corridor turns right at its end, and "
                 "doors beside them.",
                 14);
  s.corridor.length = 16;
  s.junctions.push_back({Wall::kLeft, 5.0, 2.2, 8.0});
  s.junctions.push_back({Wall::kRight, 5.0, 2.2, 8.0});
  s.junctions.push_back({Wall::kRight, 13.6, 2.2, 8.0});  // the corner at the end
  s.doors.push_back(Door(Wall::kLeft, 2.5));
  s.doors.push_back(Door(Wall::kRight, 9.0, LeafState::kOpen));
  s.doors.push_back(Door(Wall::kLeft, 10.5));
  s.path.end = 12.5;
  return s;
}

Scene Cabinet() {
  Scene s = Base("cabinet",
                 "Door-sized cabinets with handles and hinges standing against both walls (thesis "
                 "trap), then one real door.",
                 21);
  Trap t;
  t.kind = TrapKind::kCabinet;
  t.wall = Wall::kLeft;
  t.at = 3.0;
  t.width = 0.9;
  t.height = 2.0;
  t.depth = 0.5;
  s.traps.push_back(t);
  t.wall = Wall::kRight;
  t.at = 5.5;
  t.width = 1.2;
  t.depth = 0.45;
  t.colour = {200, 200, 195};
  s.traps.push_back(t);
  t.wall = Wall::kLeft;
  t.at = 8.5;
  t.width = 0.8;
  t.height = 1.95;
  t.depth = 0.6;
  t.colour = {90, 60, 40};
  s.traps.push_back(t);
  s.doors.push_back(Door(Wall::kRight, 11.5));
  s.path.end = 12.5;
  s.corridor.length = 20;
  return s;
}

Scene Stripe() {
  Scene s = Base("stripe",
                 "Painted vertical stripes and a door outline painted flat on the wall (thesis "
                 "trap), then one real door.",
                 22);
  Trap t;
  t.kind = TrapKind::kPaintedStripe;
  t.wall = Wall::kLeft;
  t.at = 3.0;
  t.width = 0.15;
  t.height = 2.7;
  t.colour = {60, 70, 120};
  s.traps.push_back(t);
  t.wall = Wall::kRight;
  t.at = 4.5;
  s.traps.push_back(t);
  Trap outline;
  outline.kind = TrapKind::kPaintedDoor;
  outline.wall = Wall::kLeft;
  outline.at = 6.5;
  outline.width = 0.95;
  outline.height = 2.05;
  outline.colour = {90, 60, 40};
  s.traps.push_back(outline);
  outline.wall = Wall::kRight;
  outline.at = 8.5;
  outline.colour = {40, 40, 45};
  s.traps.push_back(outline);
  s.doors.push_back(Door(Wall::kLeft, 11.5));
  s.path.end = 12.5;
  s.corridor.length = 20;
  return s;
}

Scene StoreDoor() {
  Scene s = Base("store_door",
                 "A hardware store: free-standing door units on display, with no wall on either "
                 "side (the thesis's door in the store), then a real door in the side wall.",
                 23);
  s.corridor.width = 9.0;
  s.corridor.height = 3.6;
  s.corridor.length = 20;
  s.corridor.wall_colour = {200, 200, 205};
  s.corridor.floor = FloorKind::kPolished;
  s.corridor.floor_colour = {170, 170, 165};
  s.lighting.light_spacing = 2.5;
  Trap t;
  t.kind = TrapKind::kStoreDoor;
  t.width = 0.91;
  t.height = 2.03;
  t.x = -1.6, t.z = 5.0, t.yaw_deg = 0;
  t.colour = {160, 110, 70};
  s.traps.push_back(t);
  t.x = 1.8, t.z = 8.0, t.yaw_deg = -20;
  t.colour = {230, 230, 225};
  s.traps.push_back(t);
  t.x = -2.2, t.z = 11.0, t.yaw_deg = 25;
  t.colour = {110, 70, 45};
  s.traps.push_back(t);
  s.doors.push_back(Door(Wall::kRight, 14.0));
  s.path.end = 14.5;
  return s;
}

Scene BulletinBoard() {
  Scene s = Base("bulletin_board",
                 "Framed cork bulletin boards with notices on both walls (thesis trap), then one "
                 "real door.",
                 24);
  Trap t;
  t.kind = TrapKind::kBulletinBoard;
  t.wall = Wall::kLeft;
  t.at = 3.0;
  t.width = 1.2;
  t.height = 0.9;
  t.bottom = 1.0;
  t.colour = {170, 120, 80};
  s.traps.push_back(t);
  t.wall = Wall::kRight;
  t.at = 5.5;
  t.width = 0.9;
  t.height = 1.2;
  t.bottom = 0.8;
  s.traps.push_back(t);
  t.wall = Wall::kLeft;
  t.at = 8.0;
  t.width = 1.0;
  t.height = 1.8;
  t.bottom = 0.3;
  s.traps.push_back(t);
  s.doors.push_back(Door(Wall::kRight, 11.0));
  s.path.end = 12.0;
  s.corridor.length = 20;
  return s;
}

Scene GlassWall() {
  Scene s = Base("glass_wall",
                 "A reflective glass wall with rectangular aluminium supports in front of an "
                 "office (thesis trap), then one real door.",
                 25);
  Trap t;
  t.kind = TrapKind::kGlassWall;
  t.wall = Wall::kRight;
  t.at = 3.0;
  t.width = 7.2;
  t.height = 2.7;
  t.spacing = 1.2;
  t.depth = 0.08;
  t.colour = {180, 182, 186};
  s.traps.push_back(t);
  s.doors.push_back(Door(Wall::kLeft, 12.0));
  s.path.end = 13.0;
  s.corridor.length = 20;
  return s;
}

Scene Dark() {
  Scene s = Corridor();
  s.name = "dark";
  s.description = "The corridor scene at night: weak light, high sensor gain and noise.";
  s.seed = 31;
  s.lighting.ambient = 0.10;
  s.lighting.light_power = 0.30;
  s.lighting.room_light = 0.25;
  s.lighting.exposure = 1.3;
  s.camera.noise_sigma = 7.0;
  return s;
}

// The proxy for the real corridor the candidate search is judged on (c270_2, README): white
// walls, dark doors in dark frames, a polished floor that mirrors every frame below the floor
// line, a bright window at the far end, and a hand-held camera that looks left and right.
Scene GlossyCorridor() {
  Scene s =
      Base("glossy_corridor",
           "Like the real corridor walked with a hand-held web camera: white walls, dark doors "
           "in dark frames on both sides, a polished floor that mirrors them, a bright window "
           "at the far end; the camera looks left and right as it goes.",
           41);
  s.corridor.width = 2.0;
  s.corridor.height = 2.8;
  s.corridor.length = 28;
  s.corridor.wall_colour = {236, 236, 232};
  s.corridor.ceiling_colour = {240, 240, 238};
  s.corridor.floor_colour = {200, 200, 196};
  s.corridor.floor = FloorKind::kPolished;
  s.corridor.window_width = 1.2;
  s.corridor.window_height = 1.6;
  s.corridor.window_bottom = 0.8;
  s.lighting.ambient = 0.45;
  s.lighting.light_spacing = 2.0;
  s.lighting.light_power = 1.1;
  s.lighting.specular_floor = 0.6;
  s.lighting.floor_mirror = 0.35;
  // Auto exposure in a white corridor: at 1.0 the lit walls are so near saturation that the
  // laser line on them is lost (measured: no wall found either side of any door).
  s.lighting.exposure = 0.8;
  s.path.speed = 0.9;
  s.path.sway_deg = 8;
  s.path.sway_hz = 0.12;
  s.path.wobble_pitch_deg = 1.2;
  s.path.wobble_roll_deg = 0.8;
  const double at[] = {3.0, 4.2, 7.0, 8.4, 11.0, 12.6, 15.0, 16.4, 19.0, 20.6};
  for (int i = 0; i < 10; ++i) {
    Doorway d = Door(i % 2 ? Wall::kRight : Wall::kLeft, at[i],
                     i == 5 ? LeafState::kOpen : LeafState::kClosed);
    // Dark brown, half the wall's grey. Near-black leaves (45 grey) return so little of
    // the red laser that no candidate verifies (measured); real dark doors are for the rig.
    d.leaf_colour = i % 3 == 0 ? Rgb{96, 66, 52} : Rgb{100, 64, 46};
    d.trim_colour = {60, 52, 46};
    d.trim_width = 0.06;
    s.doors.push_back(d);
  }
  s.path.end = 21.5;
  return s;
}

const std::vector<std::pair<std::string, std::function<Scene()>>>& Registry() {
  static const std::vector<std::pair<std::string, std::function<Scene()>>> r = {
      {"corridor", Corridor},
      {"double_doors", DoubleDoors},
      {"elevator", Elevator},
      {"junction", Junction},
      {"cabinet", Cabinet},
      {"stripe", Stripe},
      {"store_door", StoreDoor},
      {"bulletin_board", BulletinBoard},
      {"glass_wall", GlassWall},
      {"dark", Dark},
      {"glossy_corridor", GlossyCorridor}};
  return r;
}

}  // namespace

std::vector<std::string> BuiltinSceneNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Registry()) names.push_back(name);
  return names;
}

std::optional<Scene> BuiltinScene(const std::string& name) {
  for (const auto& [n, make] : Registry())
    if (n == name) return make();
  return std::nullopt;
}

}  // namespace lintel::sim
