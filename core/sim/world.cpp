// Scene -> quads. Walls are cut around their openings; each doorway gets a moulding, reveals
// (the recess in the wall's thickness), a leaf and, when open, a room behind it.
#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/util/angles.h"

namespace lintel::sim {
namespace {

cv::Vec3f Albedo(const Rgb& c) {
  return {float(c[2]) / 255.f, float(c[1]) / 255.f, float(c[0]) / 255.f};
}

// A frame on a wall: world = origin + s * along + h * up + d * out, where `out` points from
// the wall face into the corridor (d < 0 is inside the wall or the room behind it).
struct WallFrame {
  cv::Vec3d origin, along, up{0, 1, 0}, out;
  cv::Vec3d At(double s, double h, double d) const { return origin + s * along + h * up + d * out; }
};

class Builder {
 public:
  explicit Builder(const Scene& scene) : s_(scene), rng_(scene.seed) { w_.scene = scene; }

  World Build() {
    const Corridor& c = s_.corridor;
    wall_ = Material(c.wall_colour, Texture::kPaint);
    const int floor_tex = c.floor == FloorKind::kTiles      ? int(Texture::kTiles)
                          : c.floor == FloorKind::kPolished ? int(Texture::kPolished)
                                                            : int(Texture::kCarpet);
    floor_ = Material(c.floor_colour, Texture(floor_tex));
    ceiling_ = Material(c.ceiling_colour, Texture::kCeiling);
    const int light = Material({255, 255, 250}, Texture::kFlat);
    const double hw = c.width / 2;
    // Floor and ceiling of the main corridor.
    Rect({-hw, 0, 0}, {1, 0, 0}, c.width, {0, 0, 1}, c.length, {0, 1, 0}, floor_, -1, Shade::kLit,
         -hw, 0);
    Rect({-hw, c.height, 0}, {1, 0, 0}, c.width, {0, 0, 1}, c.length, {0, -1, 0}, ceiling_, -1,
         Shade::kLit, -hw, 0);
    for (double z = s_.lighting.light_spacing / 2;
         z <= c.length - s_.lighting.light_spacing / 2 + 1e-9; z += s_.lighting.light_spacing) {
      w_.lights.push_back({{0, c.height, z}});
      Rect({-0.3, c.height - 0.003, z - 0.6}, {1, 0, 0}, 0.6, {0, 0, 1}, 1.2, {0, -1, 0}, light, -1,
           Shade::kEmissive);
    }
    for (Wall wall : {Wall::kLeft, Wall::kRight}) BuildSideWall(wall);
    BuildEndWall();
    for (size_t i = 0; i < s_.traps.size(); ++i) BuildTrap(static_cast<int>(i));
    return std::move(w_);
  }

 private:
  WallFrame Frame(Wall wall) const {
    const Corridor& c = s_.corridor;
    if (wall == Wall::kLeft) return {{-c.width / 2, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    if (wall == Wall::kRight) return {{c.width / 2, 0, 0}, {0, 0, 1}, {0, 1, 0}, {-1, 0, 0}};
    return {{0, 0, c.length}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  }

  int Material(const Rgb& colour, Texture texture, bool glass = false, float laser_gain = 1.f) {
    w_.materials.push_back({Albedo(colour), texture, glass, laser_gain});
    return static_cast<int>(w_.materials.size()) - 1;
  }

  // A rectangle from p0 along e1 (length l1) and e2 (length l2), turned so that its lit side
  // faces `facing`.
  void Rect(const cv::Vec3d& p0, cv::Vec3d e1, double l1, cv::Vec3d e2, double l2,
            const cv::Vec3d& facing, int material, int object, Shade shade = Shade::kLit,
            double tu0 = 0, double tv0 = 0, bool two_sided = false, bool glass = false) {
    if (l1 <= 1e-6 || l2 <= 1e-6) return;
    e1 = cv::normalize(e1);
    e2 = cv::normalize(e2);
    cv::Vec3d n = e1.cross(e2);
    if (n.dot(facing) < 0) {  // swap edges so that n faces `facing`
      std::swap(e1, e2);
      std::swap(l1, l2);
      std::swap(tu0, tv0);
      n = -n;
    }
    Quad q;
    q.p0 = p0;
    q.u = e1;
    q.v = e2;
    q.n = n;
    q.lu = l1;
    q.lv = l2;
    q.tex_u0 = tu0;
    q.tex_v0 = tv0;
    q.material = material;
    q.object = object;
    q.shade = shade;
    q.two_sided = two_sided;
    q.light_scale = scale_;
    (glass ? w_.glass : w_.quads).push_back(q);
  }

  // A rectangle in a wall frame: s in [s0, s1], h in [h0, h1] at distance d from the face.
  void WallRect(const WallFrame& f, double s0, double s1, double h0, double h1, double d,
                int material, int object, Shade shade = Shade::kLit) {
    Rect(f.At(s0, h0, d), f.along, s1 - s0, f.up, h1 - h0, f.out, material, object, shade, s0, h0);
  }

  // An axis-aligned box in a wall frame (s, h, d ranges); faces toward the corridor side,
  // the two ends, and the top. The back (against the wall) and bottom are never seen.
  void Box(const WallFrame& f, double s0, double s1, double h0, double h1, double d0, double d1,
           int material, int object, Shade shade = Shade::kLit) {
    WallRect(f, s0, s1, h0, h1, d1, material, object, shade);
    Rect(f.At(s0, h0, d0), f.up, h1 - h0, f.out, d1 - d0, -f.along, material, object, shade);
    Rect(f.At(s1, h0, d0), f.up, h1 - h0, f.out, d1 - d0, f.along, material, object, shade);
    Rect(f.At(s0, h1, d0), f.along, s1 - s0, f.out, d1 - d0, f.up, material, object, shade);
    Rect(f.At(s0, h0, d0), f.along, s1 - s0, f.out, d1 - d0, -f.up, material, object, shade);
  }

  // A room (or side corridor) behind an opening: s in [s0, s1], depth below d = -d0.
  // `light` scales the room's light (a side corridor is lit like the corridor).
  void Room(const WallFrame& f, double s0, double s1, double d0, double depth, Shade shade,
            const Rgb& colour, float light = 1.0f, int floor = -1) {
    const Corridor& c = s_.corridor;
    const int walls = Material(colour, Texture::kPaint);
    if (floor < 0) floor = Material({110, 105, 100}, Texture::kCarpet);
    const float saved = scale_;
    scale_ = light;
    const double d1 = -d0 - depth;
    Rect(f.At(s0, 0, d1), f.along, s1 - s0, f.out, depth, f.up, floor, -1, shade);
    Rect(f.At(s0, c.height, d1), f.along, s1 - s0, f.out, depth, -f.up, ceiling_, -1, shade);
    WallRect(f, s0, s1, 0, c.height, d1, walls, -1, shade);
    Rect(f.At(s0, 0, d1), f.up, c.height, f.out, depth, f.along, walls, -1, shade);
    Rect(f.At(s1, 0, d1), f.up, c.height, f.out, depth, -f.along, walls, -1, shade);
    scale_ = saved;
  }

  void BuildSideWall(Wall wall) {
    const Corridor& c = s_.corridor;
    const WallFrame f = Frame(wall);
    struct Cut {
      double a, b, top;  // opening along the wall and its top (c.height for full height)
    };
    std::vector<Cut> cuts;
    for (size_t i = 0; i < s_.doors.size(); ++i) {
      const Doorway& d = s_.doors[i];
      if (d.wall != wall) continue;
      cuts.push_back({d.at, d.at + d.width, d.height});
      BuildDoor(f, static_cast<int>(i));
    }
    for (size_t i = 0; i < s_.junctions.size(); ++i) {
      const Junction& j = s_.junctions[i];
      if (j.wall != wall) continue;
      cuts.push_back({j.at, j.at + j.width, c.height});
      const int object = Object(ObjectKind::kJunction, static_cast<int>(i), wall, f, j.at,
                                j.at + j.width, 0, c.height, 0);
      (void)object;
      Room(f, j.at, j.at + j.width, 0, j.depth, Shade::kRoom, c.wall_colour, 1.7f, floor_);
    }
    for (size_t i = 0; i < s_.traps.size(); ++i) {
      const Trap& t = s_.traps[i];
      if (t.kind != TrapKind::kGlassWall || t.wall != wall) continue;
      cuts.push_back({t.at, t.at + t.width, c.height});
    }
    std::sort(cuts.begin(), cuts.end(), [](const Cut& x, const Cut& y) { return x.a < y.a; });
    double s = 0;
    for (const Cut& cut : cuts) {
      WallRect(f, s, cut.a, 0, c.height, 0, wall_, -1);
      WallRect(f, cut.a, cut.b, cut.top, c.height, 0, wall_, -1);
      s = cut.b;
    }
    WallRect(f, s, c.length, 0, c.height, 0, wall_, -1);
    // Skirting board: a dark strip along the foot of the wall.
    const int skirting = Material({70, 66, 60}, Texture::kFlat);
    double k = 0;
    for (const Cut& cut : cuts) {
      WallRect(f, k, cut.a, 0, 0.08, 0.004, skirting, -1);
      k = cut.b;
    }
    WallRect(f, k, c.length, 0, 0.08, 0.004, skirting, -1);
  }

  void BuildEndWall() {
    const Corridor& c = s_.corridor;
    if (!c.end_wall) {
      Rect({-c.width / 2, 0, 0}, {1, 0, 0}, c.width, {0, 1, 0}, c.height, {0, 0, 1}, wall_, -1);
      return;
    }
    const WallFrame f = Frame(Wall::kEnd);
    std::vector<std::pair<double, double>> cuts;
    double s = -c.width / 2;
    std::vector<const Doorway*> doors;
    for (size_t i = 0; i < s_.doors.size(); ++i) {
      if (s_.doors[i].wall != Wall::kEnd) continue;
      BuildDoor(f, static_cast<int>(i));
      doors.push_back(&s_.doors[i]);
    }
    std::sort(doors.begin(), doors.end(), [](auto* x, auto* y) { return x->at < y->at; });
    for (const Doorway* d : doors) {
      WallRect(f, s, d->at, 0, c.height, 0, wall_, -1);
      WallRect(f, d->at, d->at + d->width, d->height, c.height, 0, wall_, -1);
      s = d->at + d->width;
    }
    WallRect(f, s, c.width / 2, 0, c.height, 0, wall_, -1);
    if (c.window_width > 0) {
      // Daylight through a window: brighter than anything lit inside, just proud of the wall.
      const double hw = std::min(c.window_width, c.width) / 2;
      const double top = std::min(c.height - 0.05, c.window_bottom + c.window_height);
      WallRect(f, -hw, hw, c.window_bottom, top, 0.01, Material({250, 250, 255}, Texture::kFlat),
               -1, Shade::kEmissive);
    }
    // The wall behind the start, which only the rear sonars see.
    Rect({-c.width / 2, 0, 0}, {1, 0, 0}, c.width, {0, 1, 0}, c.height, {0, 0, 1}, wall_, -1);
  }

  int Object(ObjectKind kind, int index, Wall wall, const WallFrame& f, double s0, double s1,
             double h0, double h1, double d) {
    WorldObject o;
    o.kind = kind;
    o.index = index;
    o.wall = wall;
    o.corners[0] = f.At(s0, h0, d);
    o.corners[1] = f.At(s1, h0, d);
    o.corners[2] = f.At(s1, h1, d);
    o.corners[3] = f.At(s0, h1, d);
    o.width = s1 - s0;
    const char* what = kind == ObjectKind::kDoor       ? "door"
                       : kind == ObjectKind::kJunction ? "junction"
                                                       : "trap";
    o.label = std::string(what) + " " + std::to_string(index);
    w_.objects.push_back(o);
    return static_cast<int>(w_.objects.size()) - 1;
  }

  void BuildDoor(const WallFrame& f, int index) {
    const Doorway& d = s_.doors[index];
    const Corridor& c = s_.corridor;
    const double a = d.at, b = d.at + d.width, h = d.height, T = c.wall_thickness;
    const int object = Object(ObjectKind::kDoor, index, d.wall, f, a, b, 0, h, 0);
    w_.objects[object].label += std::string(" (") + ToString(d.wall) + ", " + ToString(d.kind) +
                                ", " + ToString(d.leaf) + ")";
    const bool elevator = d.kind == DoorKind::kElevator;
    const int trim = elevator ? Material({175, 178, 182}, Texture::kMetal, false, 0.8f)
                              : Material(d.trim_colour, Texture::kPaint);
    const int reveal = elevator ? trim : Material(d.trim_colour, Texture::kPaint);
    // Moulding on the corridor face, with its thin inner edges.
    const double tw = d.trim_width, tp = d.trim_proud;
    if (tw > 0) {
      WallRect(f, a - tw, a, 0, h + tw, tp, trim, object);
      WallRect(f, b, b + tw, 0, h + tw, tp, trim, object);
      WallRect(f, a, b, h, h + tw, tp, trim, object);
      Rect(f.At(a, 0, 0), f.up, h, f.out, tp, f.along, trim, object);
      Rect(f.At(b, 0, 0), f.up, h, f.out, tp, -f.along, trim, object);
      Rect(f.At(a, h, 0), f.along, b - a, f.out, tp, -f.up, trim, object);
      Rect(f.At(a - tw, 0, 0), f.up, h + tw, f.out, tp, -f.along, trim, object);
      Rect(f.At(b + tw, 0, 0), f.up, h + tw, f.out, tp, f.along, trim, object);
      Rect(f.At(a - tw, h + tw, 0), f.along, b - a + 2 * tw, f.out, tp, f.up, trim, object);
    }
    // Reveals: the recess through the wall's thickness, and the threshold.
    scale_ = 0.8f;
    Rect(f.At(a, 0, -T), f.up, h, f.out, T, f.along, reveal, object);
    Rect(f.At(b, 0, -T), f.up, h, f.out, T, -f.along, reveal, object);
    Rect(f.At(a, h, -T), f.along, b - a, f.out, T, -f.up, reveal, object);
    Rect(f.At(a, 0, -T), f.along, b - a, f.out, T, f.up, floor_, object);
    // Leaves, hinged at the leaf plane, swinging into the room.
    scale_ = 0.75f;
    const double angle = d.leaf == LeafState::kClosed ? 0.0
                         : d.leaf == LeafState::kOpen ? 90.0
                                                      : d.ajar_deg;
    const bool open = d.leaf != LeafState::kClosed;
    const double plane = -(elevator ? 0.08 : d.leaf_setback);  // lift doors sit 8 cm in
    const int leaf = elevator ? Material({185, 188, 192}, Texture::kMetal, false, 0.8f)
                              : Material(d.leaf_colour, Texture::kWood);
    const int metal = Material({200, 195, 170}, Texture::kMetal);
    auto swing = [&](double hinge_s, double dir, double width, double deg) {
      // dir: +1 leaf extends toward larger s from its hinge when closed.
      const double rad = DegToRad(deg);
      const cv::Vec3d hinge = f.At(hinge_s, 0, plane);
      const cv::Vec3d e = dir * std::cos(rad) * f.along - std::sin(rad) * f.out;
      Rect(hinge, e, width, f.up, h - 0.008, f.out + 0.3 * dir * f.along, leaf, object,
           open ? Shade::kRoom : Shade::kLit, 0, 0, true);
      if (d.handle && !elevator) {  // lever handle near the free edge, 1.0 m up
        const cv::Vec3d p = hinge + e * (width - 0.15) + cv::Vec3d(0, 1.0, 0);
        cv::Vec3d front = e.cross(cv::Vec3d(0, 1, 0));
        if (front.dot(f.out) < 0) front = -front;
        Rect(p + front * 0.04, e, 0.11, {0, 1, 0}, 0.025, front, metal, object,
             open ? Shade::kRoom : Shade::kLit, 0, 0, true);
      }
    };
    if (elevator) {
      // Two leaves sliding apart; open means fully retracted into the wall.
      if (!open) {
        WallRect(f, a, (a + b) / 2 - 0.002, 0, h - 0.008, plane, leaf, object);
        WallRect(f, (a + b) / 2 + 0.002, b, 0, h - 0.008, plane, leaf, object);
      }
    } else if (d.kind == DoorKind::kDouble) {
      const double half = (b - a) / 2 - 0.003;
      const double second = d.leaf == LeafState::kAjar ? 0.0 : angle;  // ajar: one leaf only
      swing(a, +1, half, angle);
      swing(b, -1, half, second);
    } else if (d.hinge == HingeSide::kFar) {
      swing(b, -1, b - a - 0.006, angle);
    } else {
      swing(a, +1, b - a - 0.006, angle);
    }
    scale_ = 1.0f;
    const double room_pad = 1.5;
    if (open || d.kind == DoorKind::kDouble || elevator) {
      if (elevator) {  // the lit cab
        Room(f, a - 0.2, b + 0.2, T, std::min(d.room_depth, 1.6), Shade::kRoom, {190, 180, 160},
             1.5f, Material({120, 110, 100}, Texture::kPolished));
      } else {
        Room(f, a - room_pad, b + room_pad, T, d.room_depth, Shade::kRoom, RoomColour());
      }
    }
  }

  Rgb RoomColour() {
    std::uniform_int_distribution<int> k(0, 3);
    static const Rgb colours[] = {
        {196, 190, 176}, {176, 190, 200}, {206, 200, 170}, {185, 185, 185}};
    return colours[k(rng_)];
  }

  void BuildTrap(int index) {
    const Trap& t = s_.traps[index];
    const Corridor& c = s_.corridor;
    if (t.kind == TrapKind::kStoreDoor) return BuildStoreDoor(index);
    const WallFrame f = Frame(t.wall);
    const double a = t.at, b = t.at + t.width;
    switch (t.kind) {
      case TrapKind::kCabinet: {
        const int object = Object(ObjectKind::kTrap, index, t.wall, f, a, b, 0, t.height, t.depth);
        w_.objects[object].label += " (cabinet)";
        const bool light_paint = t.colour[0] + t.colour[1] + t.colour[2] > 3 * 160;
        const int body = Material(t.colour, light_paint ? Texture::kPaint : Texture::kWood);
        const int dark = Material({30, 28, 26}, Texture::kFlat);
        const int metal = Material({190, 190, 195}, Texture::kMetal);
        Box(f, a, b, 0, t.height, 0, t.depth, body, object);
        const double front = t.depth + 0.002;
        WallRect(f, a + 0.01, b - 0.01, 0, 0.08, front, dark, object);  // plinth
        const bool two_doors = t.width > 1.0;
        const double mid = (a + b) / 2;
        if (two_doors)
          WallRect(f, mid - 0.003, mid + 0.003, 0.08, t.height - 0.02, front, dark, object);
        const double hx = two_doors ? mid : b - 0.08;
        for (double x :
             two_doors ? std::vector<double>{hx - 0.05, hx + 0.035} : std::vector<double>{hx})
          WallRect(f, x, x + 0.015, 0.95, 1.15, front + 0.02, metal, object);
        for (double y : {0.25, t.height - 0.35}) {  // hinges at the outer edges
          WallRect(f, a + 0.005, a + 0.02, y, y + 0.08, front, metal, object);
          if (two_doors) WallRect(f, b - 0.02, b - 0.005, y, y + 0.08, front, metal, object);
        }
        break;
      }
      case TrapKind::kPaintedStripe: {
        const int object = Object(ObjectKind::kTrap, index, t.wall, f, a, b, 0, t.height, 0);
        w_.objects[object].label += " (painted stripe)";
        WallRect(f, a, b, 0.08, t.height, 0.001, Material(t.colour, Texture::kPaint), object);
        break;
      }
      case TrapKind::kPaintedDoor: {
        const int object = Object(ObjectKind::kTrap, index, t.wall, f, a, b, 0, t.height, 0);
        w_.objects[object].label += " (painted door)";
        const int paint = Material(t.colour, Texture::kPaint);
        const int frame = Material({240, 238, 230}, Texture::kPaint);
        WallRect(f, a - 0.07, b + 0.07, 0.0, t.height + 0.07, 0.001, frame, object);
        WallRect(f, a, b, 0.0, t.height, 0.002, paint, object);
        break;
      }
      case TrapKind::kBulletinBoard: {
        const double y0 = t.bottom, y1 = t.bottom + t.height;
        const int object = Object(ObjectKind::kTrap, index, t.wall, f, a, b, y0, y1, 0.02);
        w_.objects[object].label += " (bulletin board)";
        const int frame = Material({185, 185, 188}, Texture::kMetal);
        const int cork = Material(t.colour, Texture::kCork);
        Box(f, a, b, y0, y1, 0, 0.02, frame, object);
        WallRect(f, a + 0.03, b - 0.03, y0 + 0.03, y1 - 0.03, 0.021, cork, object);
        std::uniform_real_distribution<double> u(0, 1);
        static const Rgb paper[] = {
            {245, 245, 240}, {250, 240, 150}, {250, 200, 210}, {200, 230, 250}};
        const int papers[] = {
            Material(paper[0], Texture::kFlat), Material(paper[1], Texture::kFlat),
            Material(paper[2], Texture::kFlat), Material(paper[3], Texture::kFlat)};
        for (int k = 0; k < 7; ++k) {
          const bool landscape = u(rng_) < 0.3;
          const double pw = landscape ? 0.297 : 0.21, ph = landscape ? 0.21 : 0.297;
          const double x = a + 0.05 + u(rng_) * std::max(0.0, t.width - 0.1 - pw);
          const double y = y0 + 0.05 + u(rng_) * std::max(0.0, t.height - 0.1 - ph);
          WallRect(f, x, x + pw, y, y + ph, 0.022 + 0.0005 * k, papers[k % 4], object);
        }
        break;
      }
      case TrapKind::kGlassWall: {
        const int object = Object(ObjectKind::kTrap, index, t.wall, f, a, b, 0, c.height, 0);
        w_.objects[object].label += " (glass wall)";
        const int alu = Material(t.colour, Texture::kMetal, false, 0.9f);
        const int glass = Material({200, 215, 210}, Texture::kFlat, true, 0.25f);
        const double depth = t.depth;
        const int panes = std::max(1, static_cast<int>(std::lround(t.width / t.spacing)));
        const double step = t.width / panes;
        for (int k = 0; k <= panes; ++k) {
          const double x = a + k * step;
          Box(f, x - 0.04, x + 0.04, 0, c.height, -depth, 0.0, alu, object);
        }
        Box(f, a, b, 0, 0.10, -depth, 0.0, alu, object);     // base rail
        Box(f, a, b, 2.10, 2.18, -depth, 0.0, alu, object);  // transom
        for (int k = 0; k < panes; ++k) {
          const double x0 = a + k * step + 0.04, x1 = a + (k + 1) * step - 0.04;
          Rect(f.At(x0, 0.10, -depth / 2), f.along, x1 - x0, f.up, 2.0, f.out, glass, object,
               Shade::kLit, 0, 0, true, true);
          Rect(f.At(x0, 2.18, -depth / 2), f.along, x1 - x0, f.up, c.height - 2.18, f.out, glass,
               object, Shade::kLit, 0, 0, true, true);
        }
        Room(f, a - 0.5, b + 0.5, depth, 4.0, Shade::kRoom, {190, 195, 200}, 1.5f);
        // Office furniture behind the glass: desks as boxes.
        const int desk = Material({120, 100, 80}, Texture::kWood);
        const WallFrame g = f;
        for (double x = a + 0.6; x + 1.2 < b; x += 2.4) {
          Box(g, x, x + 1.2, 0, 0.74, -depth - 2.6, -depth - 1.9, desk, -1, Shade::kRoom);
        }
        break;
      }
      case TrapKind::kStoreDoor:
        break;
    }
  }

  // A door unit standing on its own: a frame of three posts, a closed leaf and a plinth.
  void BuildStoreDoor(int index) {
    const Trap& t = s_.traps[index];
    const double yaw = DegToRad(t.yaw_deg);
    // Facing the camera (-z) at yaw 0; `along` runs to the viewer's right.
    WallFrame f;
    f.along = {std::cos(yaw), 0, -std::sin(yaw)};
    f.out = {-std::sin(yaw), 0, -std::cos(yaw)};
    f.origin = cv::Vec3d(t.x, 0, t.z) - f.along * (t.width / 2);
    const double a = 0, b = t.width, h = t.height, post = 0.07, depth = 0.12, plinth = 0.05;
    const int object =
        Object(ObjectKind::kTrap, index, Wall::kEnd, f, a, b, plinth, plinth + h, depth / 2);
    w_.objects[object].label += " (door on display)";
    const int frame = Material({235, 232, 225}, Texture::kPaint);
    const bool light_paint = t.colour[0] + t.colour[1] + t.colour[2] > 3 * 160;
    const int leaf = Material(t.colour, light_paint ? Texture::kPaint : Texture::kWood);
    const int base = Material({60, 60, 64}, Texture::kFlat);
    const int metal = Material({200, 195, 170}, Texture::kMetal);
    Box(f, a - 0.3, b + 0.3, 0, plinth, -0.3, depth + 0.3, base, object);
    WallFrame back = f;  // the same unit seen from behind: flip the frame
    back.origin = f.At(b, 0, 0);
    back.along = -f.along;
    back.out = -f.out;
    // Each post and the head as seen from the front (d in [0, depth]) and from behind.
    for (const bool front : {true, false}) {
      const WallFrame& g = front ? f : back;
      const double d0 = front ? 0 : -depth, d1 = front ? depth : 0;
      const double s0 = front ? a : b - b, s1 = front ? b : b - a;
      Box(g, s0 - post, s0, plinth, plinth + h + post, d0, d1, frame, object);
      Box(g, s1, s1 + post, plinth, plinth + h + post, d0, d1, frame, object);
      Box(g, s0, s1, plinth + h, plinth + h + post, d0, d1, frame, object);
    }
    WallRect(f, a, b, plinth, plinth + h, depth * 0.5, leaf, object);
    WallRect(back, a, b, plinth, plinth + h, -depth * 0.5, leaf, object);
    WallRect(f, b - 0.2, b - 0.08, plinth + 1.0, plinth + 1.025, depth * 0.5 + 0.03, metal, object);
  }

  const Scene& s_;
  World w_;
  std::mt19937 rng_;
  int wall_ = 0, floor_ = 0, ceiling_ = 0;
  float scale_ = 1.0f;  // light_scale of the quads being added
};

}  // namespace

World BuildWorld(const Scene& scene) { return Builder(scene).Build(); }

double CastRay(const World& world, const cv::Vec3d& o, const cv::Vec3d& d, double max_t) {
  double best = -1;
  for (const Quad& q : world.quads) {
    const double nd = q.n.dot(d);
    if (std::abs(nd) < 1e-12) continue;
    const double t = q.n.dot(q.p0 - o) / nd;
    if (t <= 1e-6 || t > max_t || (best > 0 && t >= best)) continue;
    const cv::Vec3d p = o + t * d - q.p0;
    const double u = p.dot(q.u), v = p.dot(q.v);
    if (u < 0 || u > q.lu || v < 0 || v > q.lv) continue;
    best = t;
  }
  return best;
}

}  // namespace lintel::sim
