// Lintel-coverage matching with non-maximum suppression.
#include "core/detect/coverage_match.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lintel {

CoverageOptions CoverageOptionsFor(const DetectorParams& p, int rows, int cols) {
  auto px = [&](double px240) { return ScaledPx(p.geometry, px240, rows); };
  CoverageOptions o;
  o.corner_distance = px(p.match.corner_distance);
  o.min_separation = px(p.match.min_jamb_separation);
  o.min_coverage = p.match.min_lintel_coverage;
  o.max_slope = p.horizontal.max_slope;
  o.min_aspect = p.match.min_aspect;
  o.max_aspect = p.match.max_aspect;
  o.min_jamb_ratio = p.match.min_jamb_ratio;
  o.min_height = px(p.match.min_height);
  o.nms_iou = p.match.nms_iou;  // which of overlapping boxes is the door: by geometry
  o.image_cols = p.match.border_jambs ? cols : 0;
  return o;
}

cv::Rect2f CandidateBox(const DoorCandidate& d) {
  const float x0 = std::min({d.left_jamb.a.x, d.left_jamb.b.x, d.lintel.a.x});
  const float x1 = std::max({d.right_jamb.a.x, d.right_jamb.b.x, d.lintel.b.x});
  const float y0 = std::min({d.left_jamb.b.y, d.right_jamb.b.y, d.lintel.a.y, d.lintel.b.y});
  const float y1 = std::max(d.left_jamb.a.y, d.right_jamb.a.y);
  return {x0, y0, std::max(0.f, x1 - x0), std::max(0.f, y1 - y0)};
}

float IoU(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  const float uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.f;
}

DoorCandidates SuppressOverlaps(DoorCandidates doors, double max_iou) {
  std::stable_sort(doors.begin(), doors.end(), [](const DoorCandidate& a, const DoorCandidate& b) {
    return a.score > b.score;
  });
  if (max_iou >= 1.0) return doors;
  DoorCandidates kept;
  for (const DoorCandidate& d : doors) {
    bool overlaps = false;
    for (const DoorCandidate& k : kept) {
      if (IoU(d.bbox, k.bbox) > max_iou) {
        overlaps = true;
        break;
      }
    }
    if (!overlaps) kept.push_back(d);
  }
  return kept;
}

namespace {

// Fraction of the span top_left -> top_right covered by lintel segments lying along it, and
// the uncovered length at each end, in px. Also returns the covering line's end points.
struct Coverage {
  double fraction = 0;
  double left_gap = 1e9;
  double right_gap = 1e9;
  Segment lintel;
};

Coverage MeasureCoverage(cv::Point2f tl, cv::Point2f tr, const Segments& horizontals,
                         double tolerance) {
  Coverage c;
  const cv::Point2f d = tr - tl;
  const double span = std::hypot(d.x, d.y);
  if (span < 1) return c;
  const cv::Point2f u(static_cast<float>(d.x / span), static_cast<float>(d.y / span));
  const cv::Point2f n(-u.y, u.x);
  std::vector<std::pair<double, double>> intervals;
  double offset_sum = 0, weight = 0;
  for (const Segment& h : horizontals) {
    const cv::Point2f pa = h.a - tl, pb = h.b - tl;
    const double oa = pa.dot(n), ob = pb.dot(n);
    if (std::abs(oa) > tolerance || std::abs(ob) > tolerance) continue;
    double s0 = pa.dot(u), s1 = pb.dot(u);
    if (s0 > s1) std::swap(s0, s1);
    s0 = std::max(s0, -tolerance);
    s1 = std::min(s1, span + tolerance);
    if (s1 <= s0) continue;
    intervals.emplace_back(s0, s1);
    offset_sum += (oa + ob) / 2 * (s1 - s0);
    weight += s1 - s0;
  }
  if (intervals.empty()) return c;
  std::sort(intervals.begin(), intervals.end());
  double covered = 0, cur0 = intervals[0].first, cur1 = intervals[0].second;
  double first = cur0, last = cur1;
  for (size_t i = 1; i < intervals.size(); ++i) {
    if (intervals[i].first > cur1) {
      covered += std::clamp(cur1, 0.0, span) - std::clamp(cur0, 0.0, span);
      cur0 = intervals[i].first;
    }
    cur1 = std::max(cur1, intervals[i].second);
    last = std::max(last, intervals[i].second);
  }
  covered += std::clamp(cur1, 0.0, span) - std::clamp(cur0, 0.0, span);
  c.fraction = covered / span;
  c.left_gap = std::max(0.0, first);
  c.right_gap = std::max(0.0, span - last);
  const cv::Point2f shift = n * static_cast<float>(offset_sum / weight);
  c.lintel = {tl + shift, tr + shift};
  return c;
}

}  // namespace

DoorCandidates MatchByCoverage(const Segments& verticals, const Segments& horizontals,
                               const CoverageOptions& o) {
  // Real jambs, plus a virtual jamb at each image border for doors the frame cuts.
  Segments jambs = verticals;
  std::sort(jambs.begin(), jambs.end(),
            [](const Segment& a, const Segment& b) { return a.b.x < b.b.x; });
  DoorCandidates doors;
  auto consider = [&](const Segment& left, const Segment& right, bool border) {
    const cv::Point2f tl = left.b, tr = right.b;
    const double dx = tr.x - tl.x;
    if (dx <= o.min_separation) return;
    if (std::abs(tr.y - tl.y) > o.max_slope * dx) return;
    const double ll = left.Length(), lr = right.Length();
    if (!border && std::min(ll, lr) < o.min_jamb_ratio * std::max(ll, lr)) return;
    const Coverage c = MeasureCoverage(tl, tr, horizontals, o.corner_distance);
    if (c.fraction < o.min_coverage || c.left_gap > o.corner_distance ||
        c.right_gap > o.corner_distance) {
      return;
    }
    DoorCandidate door{left, right, c.lintel, {}, 0.f, {}};
    door.bbox = CandidateBox(door);
    const double aspect = door.bbox.height / std::max(1.f, door.bbox.width);
    if (aspect < o.min_aspect || aspect > o.max_aspect || door.bbox.height < o.min_height) return;
    // Evidence: lintel coverage and how much of the door's height the jambs explain.
    const double jamb_support = std::min(
        1.0, (border ? std::max(ll, lr) : (ll + lr) / 2) / std::max(1.f, door.bbox.height));
    door.score = static_cast<float>((0.5 * c.fraction + 0.5 * jamb_support) * (border ? 0.8 : 1.0));
    doors.push_back(door);
  };
  for (size_t i = 0; i < jambs.size(); ++i) {
    for (size_t j = i + 1; j < jambs.size(); ++j) consider(jambs[i], jambs[j], false);
  }
  if (o.image_cols > 0) {
    const float right_edge = static_cast<float>(o.image_cols - 1);
    for (const Segment& jamb : jambs) {
      // The border jamb spans the same rows as the real one, starting at the lintel's border end.
      const Segment left_border{{0.f, jamb.a.y}, {0.f, jamb.b.y}};
      const Segment right_border{{right_edge, jamb.a.y}, {right_edge, jamb.b.y}};
      for (const Segment& h : horizontals) {
        if (h.a.x <= o.corner_distance && cv::norm(h.b - jamb.b) < o.corner_distance) {
          Segment border = left_border;
          border.b.y = h.a.y;
          consider(border, jamb, true);
          break;
        }
      }
      for (const Segment& h : horizontals) {
        if (h.b.x >= right_edge - o.corner_distance && cv::norm(h.a - jamb.b) < o.corner_distance) {
          Segment border = right_border;
          border.b.y = h.b.y;
          consider(jamb, border, true);
          break;
        }
      }
    }
  }
  return SuppressOverlaps(std::move(doors), o.nms_iou);
}

}  // namespace lintel
