// Collinear union of segments, repeated until no pair can be joined.
#include "core/detect/collinear_merge.h"

#include <algorithm>
#include <cmath>

namespace lintel {
namespace {

// x of a near-vertical segment at row y (extrapolated).
float XAt(const Segment& s, float y) {
  const float dy = s.b.y - s.a.y;
  if (std::abs(dy) < 1e-6f) return s.a.x;
  return s.a.x + (s.b.x - s.a.x) * (y - s.a.y) / dy;
}

float DistanceToLine(cv::Point2f p, const Segment& s) {
  const cv::Point2f d = s.b - s.a;
  const float n = std::hypot(d.x, d.y);
  if (n < 1e-6f) return static_cast<float>(cv::norm(p - s.a));
  return std::abs(d.x * (p.y - s.a.y) - d.y * (p.x - s.a.x)) / n;
}

// Grows each segment in turn by every later one it can join (rescanning after a join, since
// the grown segment may now reach others), until no pair joins.
template <typename TryJoin>
Segments MergeUntilStable(Segments segs, TryJoin try_join) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < segs.size(); ++i) {
      for (size_t j = i + 1; j < segs.size();) {
        Segment joined;
        if (try_join(segs[i], segs[j], &joined)) {
          segs[i] = joined;
          segs[j] = segs.back();
          segs.pop_back();
          changed = true;
          j = i + 1;
        } else {
          ++j;
        }
      }
    }
  }
  return segs;
}

}  // namespace

Segments MergeVerticalCollinear(const Segments& segments, double hgap, double vgap) {
  Segments segs = segments;
  for (Segment& s : segs) {
    if (s.a.y < s.b.y) std::swap(s.a, s.b);
  }
  return MergeUntilStable(std::move(segs), [&](const Segment& p, const Segment& q, Segment* out) {
    const float top = std::min(p.b.y, q.b.y), bottom = std::max(p.a.y, q.a.y);
    const float gap = std::max(p.b.y, q.b.y) - std::min(p.a.y, q.a.y);  // > 0: rows between
    if (gap > vgap) return false;
    // Compare where they meet (or the middle of the overlap), each on its own line.
    const float y_meet = (std::max(p.b.y, q.b.y) + std::min(p.a.y, q.a.y)) / 2;
    if (std::abs(XAt(p, y_meet) - XAt(q, y_meet)) > hgap) return false;
    // The longer segment's direction, refitted through the length-weighted mean position.
    const Segment& longer = p.Length() >= q.Length() ? p : q;
    const float wp = p.Length(), wq = q.Length();
    const float mid_y = (top + bottom) / 2;
    const float mid_x = (XAt(p, mid_y) * wp + XAt(q, mid_y) * wq) / (wp + wq);
    const float slope = (longer.b.x - longer.a.x) / std::min(-1e-6f, longer.b.y - longer.a.y);
    *out = {{mid_x + slope * (bottom - mid_y), bottom}, {mid_x + slope * (top - mid_y), top}};
    return true;
  });
}

Segments MergeHorizontalCollinear(const Segments& segments, double hgap, double vgap) {
  Segments segs = segments;
  for (Segment& s : segs) {
    if (s.a.x > s.b.x) std::swap(s.a, s.b);
  }
  return MergeUntilStable(std::move(segs), [&](const Segment& p, const Segment& q, Segment* out) {
    const cv::Point2f dp = p.b - p.a, dq = q.b - q.a;
    const float lp = p.Length(), lq = q.Length();
    if (lp < 1e-3f || lq < 1e-3f) return false;
    // Directions within about 6 degrees.
    const float cross = std::abs(dp.x * dq.y - dp.y * dq.x) / (lp * lq);
    if (cross > 0.1f) return false;
    const Segment& longer = lp >= lq ? p : q;
    const Segment& shorter = lp >= lq ? q : p;
    if (DistanceToLine(shorter.a, longer) > vgap || DistanceToLine(shorter.b, longer) > vgap) {
      return false;
    }
    // Gap along the longer segment's direction.
    const cv::Point2f u = (longer.b - longer.a) / longer.Length();
    auto along = [&](cv::Point2f pt) { return (pt - longer.a).dot(u); };
    const float s0 = std::min(along(shorter.a), along(shorter.b));
    const float s1 = std::max(along(shorter.a), along(shorter.b));
    const float l1 = longer.Length();
    const float gap = std::max(s0 - l1, 0.f - s1);
    if (gap > hgap) return false;
    const float lo = std::min(0.f, s0), hi = std::max(l1, s1);
    *out = {longer.a + u * lo, longer.a + u * hi};
    return true;
  });
}

}  // namespace lintel
