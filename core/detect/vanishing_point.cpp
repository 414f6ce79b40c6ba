#include "core/detect/vanishing_point.h"

#include <algorithm>
#include <cmath>

#include "core/util/angles.h"

namespace lintel {

namespace {

// Segments shorter than this (working px, about 20 frame px) have too little direction.
constexpr float kMinLength = 10;
// |dy/dx| range of a segment that points at a vanishing point: flatter ones are lintels seen
// square on (parallel to the image: they meet anywhere), steeper ones are not a corridor's.
constexpr float kMinSlope = 0.1f, kMaxSlope = 2.0f;
constexpr size_t kMaxSegments = 32;  // the longest: 32 x 32 pairs is a few microseconds
// A segment passes through a point when the line from its midpoint to the point is within
// this of its own direction (radians; 1.5 deg, a pixel over 40 px).
constexpr double kMaxAngle = DegToRad(1.5);
constexpr int kMinSegments = 3;
constexpr float kMinSupport = 40;  // summed length through the point, working px

struct Line {
  cv::Point2d mid, dir;  // dir: unit, pointing to growing x
  cv::Point3d h;         // homogeneous, (h.x, h.y) unit normal
  float length;
  bool falling;
};

bool Through(const Line& l, const cv::Point2d& p) {
  const cv::Point2d d = p - l.mid;
  const double n = std::hypot(d.x, d.y);
  if (n < 1) return true;
  const double cross = std::abs(d.x * l.dir.y - d.y * l.dir.x) / n;  // sin of the angle
  return cross < std::sin(kMaxAngle);
}

}  // namespace

std::optional<VanishingPoint> FindVanishingPoint(const Segments& segments, cv::Size working) {
  std::vector<Line> lines;
  for (const Segment& s : segments) {
    const cv::Point2d a = s.a, b = s.b;
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < kMinLength || std::abs(dx) < 1e-6) continue;
    const double slope = std::abs(dy / dx);
    if (slope < kMinSlope || slope > kMaxSlope) continue;
    Line l;
    l.mid = (a + b) * 0.5;
    l.dir = (dx > 0 ? 1.0 : -1.0) * cv::Point2d(dx, dy) / len;
    const cv::Point3d h = cv::Point3d(a.x, a.y, 1).cross(cv::Point3d(b.x, b.y, 1));
    l.h = h / std::hypot(h.x, h.y);
    l.length = float(len);
    l.falling = l.dir.y > 0;
    lines.push_back(l);
  }
  std::sort(lines.begin(), lines.end(),
            [](const Line& x, const Line& y) { return x.length > y.length; });
  if (lines.size() > kMaxSegments) lines.resize(kMaxSegments);

  const double w = working.width, ht = working.height;
  std::optional<cv::Point2d> best;
  float best_support = 0;
  for (size_t i = 0; i < lines.size(); ++i)
    for (size_t j = i + 1; j < lines.size(); ++j) {
      if (lines[i].falling == lines[j].falling) continue;  // well-conditioned pairs only
      const cv::Point3d x = lines[i].h.cross(lines[j].h);
      if (std::abs(x.z) < 1e-9) continue;
      const cv::Point2d p(x.x / x.z, x.y / x.z);
      if (p.x < -w || p.x > 2 * w || p.y < -ht || p.y > 2 * ht) continue;
      float support = 0;
      for (const Line& l : lines)
        if (Through(l, p)) support += l.length;
      if (support > best_support) best_support = support, best = p;
    }
  if (!best) return std::nullopt;

  // Refined: the point nearest all the lines through it, each weighted by its length.
  VanishingPoint vp;
  cv::Matx22d a = cv::Matx22d::zeros();
  cv::Vec2d r(0, 0);
  int count = 0;
  for (const Line& l : lines) {
    if (!Through(l, *best)) continue;
    const cv::Vec2d n(l.h.x, l.h.y);
    a += double(l.length) * n * n.t();
    r += double(l.length) * -l.h.z * n;
    vp.support += l.length;
    ++(l.falling ? vp.falling : vp.rising);
    ++count;
  }
  if (count < kMinSegments || vp.falling == 0 || vp.rising == 0 || vp.support < kMinSupport)
    return std::nullopt;
  const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  vp.point = cv::Point2f(*best);
  if (std::abs(det) > 1e-9) {
    const cv::Point2d p((a(1, 1) * r[0] - a(0, 1) * r[1]) / det,
                        (a(0, 0) * r[1] - a(1, 0) * r[0]) / det);
    if (cv::norm(p - *best) < 10) vp.point = cv::Point2f(p);  // else an ill-conditioned fit
  }
  return vp;
}

}  // namespace lintel
