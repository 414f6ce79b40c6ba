// The scene turned into geometry: textured rectangles ("quads"), ceiling lights, and the
// objects ground truth reports on (doorway openings, junctions, traps).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/sim/scene.h"

namespace lintel::sim {

enum class Texture : uint8_t {
  kFlat,
  kPaint,
  kWood,
  kTiles,
  kPolished,
  kCarpet,
  kCeiling,
  kMetal,
  kCork
};
inline constexpr int kTextureCount = 9;

// How a quad is lit: by the corridor's ceiling lights, by the dimmer light of a room behind
// a doorway, or not at all (a light panel).
enum class Shade : uint8_t { kLit, kRoom, kEmissive };

struct Material {
  cv::Vec3f albedo;  // BGR reflectance 0-1
  Texture texture = Texture::kFlat;
  bool glass = false;       // drawn as a transparent, reflective overlay
  float laser_gain = 1.0f;  // return of the red laser relative to a matte surface of this albedo
};

struct Quad {
  cv::Vec3d p0;    // corner
  cv::Vec3d u, v;  // unit edge directions; the lit side faces n = u x v
  cv::Vec3d n;
  double lu = 0, lv = 0;          // edge lengths
  double tex_u0 = 0, tex_v0 = 0;  // texture coordinates of p0 (m), so split walls line up
  int material = 0;
  int object = -1;  // index into World::objects, -1 for plain structure
  Shade shade = Shade::kLit;
  float light_scale = 1.0f;  // < 1 in recesses, which the ceiling lights reach less
  bool two_sided = false;
};

struct Light {  // a ceiling panel facing down
  cv::Vec3d centre;
};

enum class ObjectKind { kDoor, kJunction, kTrap };

// The rectangle ground truth reports: a doorway's clear opening in the wall face, a
// junction's opening, or a trap's front face. Corners: bottom-left, bottom-right, top-right,
// top-left as seen from the corridor.
struct WorldObject {
  ObjectKind kind = ObjectKind::kDoor;
  int index = 0;      // into Scene::doors / junctions / traps
  std::string label;  // "door 3 (left, single, ajar)"
  Wall wall = Wall::kLeft;
  cv::Vec3d corners[4];
  double width = 0;
};

struct World {
  Scene scene;
  std::vector<Material> materials;
  std::vector<Quad> quads;  // opaque
  std::vector<Quad> glass;  // transparent panes
  std::vector<Light> lights;
  std::vector<WorldObject> objects;
};

World BuildWorld(const Scene& scene);

// Nearest opaque hit of a ray (direction need not be unit), as the ray parameter, or a
// negative value when nothing is hit within `max_t`. Used by the sonar simulation.
double CastRay(const World& world, const cv::Vec3d& origin, const cv::Vec3d& direction,
               double max_t);

}  // namespace lintel::sim
