// A synthetic indoor scene: a straight corridor with doorways, junctions and the thesis's
// traps, plus the camera rig, lighting, sensor and the chair's path. Distances are metres,
// angles degrees, colours RGB 0-255. World frame: x to the right of the corridor's axis, y up
// from the floor, z along the corridor from its start. docs/sim-scenes.md documents the JSON.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace lintel::sim {

using Rgb = std::array<int, 3>;

enum class Wall { kLeft, kRight, kEnd };
enum class LeafState { kClosed, kOpen, kAjar };
enum class DoorKind { kSingle, kDouble, kElevator };
enum class HingeSide { kNear, kFar };  // hinge at the jamb nearer to / further from z = 0
enum class TrapKind {
  kCabinet,
  kPaintedStripe,
  kPaintedDoor,
  kBulletinBoard,
  kStoreDoor,
  kGlassWall
};
enum class FloorKind { kTiles, kPolished, kCarpet };

struct Doorway {
  Wall wall = Wall::kLeft;
  double at = 0.0;  // along the wall: z of the near jamb (side walls) or x of the left jamb (end)
  double width = 0.91;   // clear opening
  double height = 2.03;  // clear opening
  DoorKind kind = DoorKind::kSingle;
  LeafState leaf = LeafState::kClosed;
  double ajar_deg = 30.0;  // leaf angle out of the wall plane when ajar
  HingeSide hinge = HingeSide::kFar;
  double trim_width = 0.07;    // moulding around the opening on the corridor face
  double trim_proud = 0.015;   // moulding thickness in front of the wall face
  double leaf_setback = 0.10;  // closed leaf behind the wall face (inside the recess)
  double room_depth = 3.5;     // room behind an open or ajar door
  Rgb leaf_colour{150, 100, 60};
  Rgb trim_colour{235, 232, 225};
  bool handle = true;
};

struct Junction {  // a side corridor opening, floor to ceiling
  Wall wall = Wall::kRight;
  double at = 0.0;
  double width = 2.0;
  double depth = 6.0;  // how far the side corridor runs
};

struct Trap {
  TrapKind kind = TrapKind::kCabinet;
  Wall wall = Wall::kLeft;  // side walls only; a store door stands free (uses x, z, yaw)
  double at = 0.0;
  double width = 0.9;
  double height = 2.0;
  double depth = 0.5;       // cabinet: front face distance from the wall
  double bottom = 0.0;      // bulletin board: lower edge above the floor
  double spacing = 1.2;     // glass wall: mullion spacing
  double x = 0.0, z = 0.0;  // store door: centre on the floor
  double yaw_deg = 0.0;     // store door: 0 faces the camera path
  Rgb colour{120, 80, 50};
};

struct Corridor {
  double width = 2.2;
  double height = 2.7;
  double length = 30.0;
  double wall_thickness = 0.15;
  Rgb wall_colour{214, 208, 194};
  Rgb ceiling_colour{232, 232, 228};
  Rgb floor_colour{150, 140, 122};
  FloorKind floor = FloorKind::kTiles;
  bool end_wall = true;
  // A window in the end wall (bright daylight, emissive), centred; width 0: none.
  double window_width = 0, window_height = 1.5, window_bottom = 0.7;  // m
};

struct Lighting {
  double ambient = 0.35;         // fraction of full light everywhere
  double light_spacing = 3.0;    // ceiling panels along the axis
  double light_power = 1.0;      // 1 = a normally lit corridor
  double room_light = 0.55;      // relative light in rooms behind doors
  double specular_floor = 0.35;  // strength of light reflections on the floor
  double exposure = 1.0;         // camera exposure multiplier
  // Share of the scene mirrored in the floor, as in polished stone that shows every door
  // frame upside down below the floor line (0: none; each frame is then rendered twice).
  double floor_mirror = 0.0;
};

struct CameraModel {
  double hfov_deg = 60.0;          // Logitech QuickCam Pro 4000 class web camera at 640x480
  double k1 = 0.0, k2 = 0.0;       // radial distortion of normalised coordinates
  double noise_sigma = 2.0;        // grey levels
  double exposure_s = 1.0 / 30.0;  // shutter: motion blur
  bool motion_blur = true;
  int jpeg_quality = 0;  // 0: no compression artefacts
  double fps = 15.0;
};

struct Rig {
  double laser_height = 0.80;         // laser above the floor, on the pan/tilt unit
  double camera_above_laser = 0.305;  // the thesis's 12 in extension
  double laser_pitch_deg = 0.5;       // camera axis pitched down relative to the laser plane
  double laser_power = 1.0;
  double pan_deg = 0.0, tilt_deg = 0.0;  // fixed pan/tilt when no device is attached
};

struct Path {
  double start = 0.5, end = 24.0;  // z range the chair drives
  double x = 0.0;                  // lateral offset from the axis
  double speed = 0.8;              // m/s
  double wobble_pitch_deg = 0.6, wobble_roll_deg = 0.5;
  double wobble_hz = 1.3;
  // A hand-held camera looking left and right as it walks: yaw amplitude and rate.
  double sway_deg = 0.0, sway_hz = 0.15;
  // The chair stands at path.end this long after arriving (s): a calibration target, or a
  // doorway watched from one place.
  double hold_s = 0.0;
};

struct Scene {
  std::string name;
  std::string description;
  unsigned seed = 1;
  Corridor corridor;
  Lighting lighting;
  CameraModel camera;
  Rig rig;
  Path path;
  std::vector<Doorway> doors;
  std::vector<Junction> junctions;
  std::vector<Trap> traps;
};

const char* ToString(Wall w);
const char* ToString(LeafState s);
const char* ToString(DoorKind k);
const char* ToString(TrapKind k);

}  // namespace lintel::sim
