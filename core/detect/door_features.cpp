// Jamb-pair candidates and their measurements.
#include "core/detect/door_features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/detect/box_sum.h"
#include "core/detect/coverage_match.h"

namespace lintel {
namespace {

float Top(const Segment& s) { return std::min(s.a.y, s.b.y); }
float Bottom(const Segment& s) { return std::max(s.a.y, s.b.y); }
float MidX(const Segment& s) { return 0.5f * (s.a.x + s.b.x); }

struct Region {
  double mean = 0, sd = 0;
  bool valid = false;
};
Region Grey(const FrameEvidence& e, double x0, double y0, double x1, double y1) {
  const BoxSum s = SumOver(e.grey, x0, y0, x1, y1);
  if (s.area < 4) return {};
  const BoxSum q = SumOver(e.grey_sq, x0, y0, x1, y1);
  const double mean = s.sum / s.area;
  return {mean, std::sqrt(std::max(0.0, q.sum / q.area - mean * mean)), true};
}

// Share of [tl, tr] covered by horizontal segments lying along it (within `tolerance`).
double TopCoverage(cv::Point2f tl, cv::Point2f tr, const Segments& horizontals, double tolerance) {
  const cv::Point2f d = tr - tl;
  const double span = std::hypot(d.x, d.y);
  if (span < 1) return 0;
  const cv::Point2f u(float(d.x / span), float(d.y / span)), n(-u.y, u.x);
  std::vector<std::pair<double, double>> spans;
  for (const Segment& h : horizontals) {
    const cv::Point2f pa = h.a - tl, pb = h.b - tl;
    if (std::abs(pa.dot(n)) > tolerance || std::abs(pb.dot(n)) > tolerance) continue;
    double s0 = pa.dot(u), s1 = pb.dot(u);
    if (s0 > s1) std::swap(s0, s1);
    s0 = std::max(s0, 0.0);
    s1 = std::min(s1, span);
    if (s1 > s0) spans.emplace_back(s0, s1);
  }
  std::sort(spans.begin(), spans.end());
  double covered = 0, end = 0;
  for (const auto& [a, b] : spans) {
    if (b <= end) continue;
    covered += b - std::max(a, end);
    end = b;
  }
  return covered / span;
}

double TiltDeg(const Segment& s) {
  return std::atan2(double(s.b.x - s.a.x), double(s.a.y - s.b.y)) * 180.0 / CV_PI;
}

}  // namespace

const char* DoorFeatureName(int f) {
  static const char* const kNames[kDoorFeatureCount] = {
      "log_aspect",        "height_share",    "width_share",   "top_row",         "bottom_row",
      "centre_column",     "jamb_ratio",      "jamb_overlap",  "jamb_support",    "jamb_tilt",
      "left_jamb_edge",    "right_jamb_edge", "lintel_edge",   "floor_edge",      "inside_vertical",
      "inside_horizontal", "leaf_level",      "leaf_texture",  "left_contrast",   "right_contrast",
      "wall_difference",   "wall_texture",    "above_horizon", "lintel_coverage", "inside_jambs",
      "at_border"};
  return f >= 0 && f < kDoorFeatureCount ? kNames[f] : "?";
}

void MakeEvidence(const cv::Mat& working, const cv::Mat& vertical_edges,
                  const cv::Mat& horizontal_edges, double horizon_row, FrameEvidence* out) {
  FrameEvidence& e = *out;
  e.size = working.size();
  cv::integral(working, e.grey, e.grey_sq, CV_64F, CV_64F);
  cv::integral(vertical_edges, e.vertical, CV_64F);
  if (!horizontal_edges.empty())
    cv::integral(horizontal_edges, e.horizontal, CV_64F);
  else
    e.horizontal.release();
  e.horizon_row = horizon_row >= 0 ? horizon_row : working.rows / 2.0;
}

FrameEvidence MakeEvidence(const cv::Mat& working, const cv::Mat& vertical_edges,
                           const cv::Mat& horizontal_edges, double horizon_row) {
  FrameEvidence e;
  MakeEvidence(working, vertical_edges, horizontal_edges, horizon_row, &e);
  return e;
}

DoorCandidates PairCandidates(const Segments& verticals, cv::Size size, const PairOptions& o) {
  Segments v = verticals;
  std::sort(v.begin(), v.end(),
            [](const Segment& a, const Segment& b) { return MidX(a) < MidX(b); });
  DoorCandidates out;
  for (size_t i = 0; i < v.size(); ++i) {
    const Segment& l = v[i];
    const double hl = Bottom(l) - Top(l);
    for (size_t j = i + 1; j < v.size(); ++j) {
      const Segment& r = v[j];
      const double w = MidX(r) - MidX(l);
      if (w < o.min_width) continue;
      if (w > o.max_width_share * size.width) break;
      const double hr = Bottom(r) - Top(r);
      const double shorter = std::min(hl, hr);
      if (shorter < o.min_jamb_ratio * std::max(hl, hr)) continue;
      const double overlap = std::min(Bottom(l), Bottom(r)) - std::max(Top(l), Top(r));
      if (overlap < o.min_overlap * shorter) continue;
      const double y0 = std::min(Top(l), Top(r)), y1 = std::max(Bottom(l), Bottom(r));
      const double h = y1 - y0;
      if (h < o.min_height || h / w < o.min_aspect || h / w > o.max_aspect) continue;
      DoorCandidate d;
      d.cue = DoorCandidate::Cue::kPair;
      d.left_jamb = {{l.a.x, Bottom(l)}, {l.b.x, Top(l)}};
      d.right_jamb = {{r.a.x, Bottom(r)}, {r.b.x, Top(r)}};
      d.lintel = {d.left_jamb.b, d.right_jamb.b};
      d.bbox = CandidateBox(d);
      out.push_back(d);
    }
  }
  if (out.size() > o.max_candidates) {
    std::nth_element(out.begin(), out.begin() + std::ptrdiff_t(o.max_candidates), out.end(),
                     [](const DoorCandidate& a, const DoorCandidate& b) {
                       return a.bbox.height > b.bbox.height;
                     });
    out.resize(o.max_candidates);
  }
  return out;
}

DoorFeatures MeasureFeatures(const DoorCandidate& d, const FrameEvidence& e,
                             const Segments& verticals, const Segments& horizontals) {
  DoorFeatures f{};
  const double W = e.size.width, H = e.size.height;
  const cv::Rect2f& b = d.bbox;
  const double w = std::max(1.f, b.width), h = std::max(1.f, b.height);
  const double x0 = b.x, x1 = b.x + b.width, y0 = b.y, y1 = b.y + b.height;
  f[kLogAspect] = float(std::log(h / w));
  f[kHeightShare] = float(h / H);
  f[kWidthShare] = float(w / W);
  f[kTopRow] = float(y0 / H);
  f[kBottomRow] = float(y1 / H);
  f[kCentreColumn] = float(std::abs((x0 + x1) / 2 - W / 2) / W);
  const double ll = Bottom(d.left_jamb) - Top(d.left_jamb),
               lr = Bottom(d.right_jamb) - Top(d.right_jamb);
  f[kJambRatio] = float(std::min(ll, lr) / std::max(1.0, std::max(ll, lr)));
  const double overlap = std::min(Bottom(d.left_jamb), Bottom(d.right_jamb)) -
                         std::max(Top(d.left_jamb), Top(d.right_jamb));
  f[kJambOverlap] = float(std::clamp(overlap / std::max(1.0, std::min(ll, lr)), 0.0, 1.0));
  f[kJambSupport] = float(std::min(1.0, (ll + lr) / 2 / h));
  f[kJambTilt] = float(std::abs(TiltDeg(d.left_jamb) - TiltDeg(d.right_jamb)));

  // Edge strengths in thin strips: the jambs (3 px wide), the top and bottom (5 px high).
  const double strip = std::max(1.5, std::min(3.0, w / 8));
  const double xl = MidX(d.left_jamb), xr = MidX(d.right_jamb);
  f[kLeftJambEdge] = float(
      SumOver(e.vertical, xl - strip, Top(d.left_jamb), xl + strip, Bottom(d.left_jamb)).Mean() /
      255);
  f[kRightJambEdge] = float(
      SumOver(e.vertical, xr - strip, Top(d.right_jamb), xr + strip, Bottom(d.right_jamb)).Mean() /
      255);
  if (!e.horizontal.empty()) {
    f[kLintelEdge] = float(SumOver(e.horizontal, x0, y0 - 2.5, x1, y0 + 2.5).Mean() / 255);
    f[kFloorEdge] = float(SumOver(e.horizontal, x0, y1 - 2.5, x1, y1 + 2.5).Mean() / 255);
  }
  const double inset = std::max(1.0, w / 8);
  const double ix0 = xl + inset, ix1 = xr - inset, iy0 = y0 + h * 0.08, iy1 = y1 - h * 0.05;
  f[kInsideVertical] = float(SumOver(e.vertical, ix0, iy0, ix1, iy1).Mean() / 255);
  if (!e.horizontal.empty())
    f[kInsideHorizontal] = float(SumOver(e.horizontal, ix0, iy0, ix1, iy1).Mean() / 255);
  const Region leaf = Grey(e, ix0, iy0, ix1, iy1);
  f[kLeafLevel] = float(leaf.mean / 255);
  f[kLeafTexture] = float(leaf.sd / 255);
  // The wall strips beside the jambs, as wide as half the door, a gap of an eighth from it.
  const double gap = std::max(1.0, w / 8), wall = std::max(2.0, w / 2);
  const Region left =
      xl - gap - 2 >= 0 ? Grey(e, std::max(0.0, xl - gap - wall), iy0, xl - gap, iy1) : Region{};
  const Region right =
      xr + gap + 2 <= W ? Grey(e, xr + gap, iy0, std::min(W, xr + gap + wall), iy1) : Region{};
  auto contrast = [&](const Region& r) {
    return r.valid ? float((r.mean - leaf.mean) / std::max(1.0, std::max(r.mean, leaf.mean))) : 0.f;
  };
  f[kLeftContrast] = contrast(left);
  f[kRightContrast] = contrast(right);
  f[kWallDifference] =
      left.valid && right.valid ? float(std::abs(left.mean - right.mean) / 255) : 0.f;
  f[kWallTexture] = float(((left.valid ? left.sd : 0) + (right.valid ? right.sd : 0)) /
                          std::max(1, int(left.valid) + int(right.valid)) / 255);
  f[kAboveHorizon] = float(std::clamp((e.horizon_row - y0) / h, -1.0, 2.0));
  f[kLintelCoverage] = float(TopCoverage(d.left_jamb.b, d.right_jamb.b, horizontals, 4));
  int inside = 0;
  for (const Segment& s : verticals) {
    const float x = MidX(s);
    if (x > xl + inset && x < xr - inset && Bottom(s) - Top(s) > 0.3 * h) ++inside;
  }
  f[kInsideJambs] = float(std::min(1.0, inside / 4.0));
  f[kAtBorder] = float(x0 <= 1 || x1 >= W - 2);
  return f;
}

MeasuredCandidates MeasureCandidates(const cv::Mat& working, const cv::Mat& vertical_edges,
                                     const cv::Mat& horizontal_edges, const Segments& verticals,
                                     const Segments& horizontals, double horizon_row,
                                     const PairOptions& options) {
  MeasuredCandidates out;
  out.doors = PairCandidates(verticals, working.size(), options);
  if (out.doors.empty()) return out;
  // The integral images (2.5 MB a frame at 320 x 240) are made in the same buffers frame after
  // frame: fresh ones cost more in page faults than the sums themselves.
  thread_local FrameEvidence e;
  MakeEvidence(working, vertical_edges, horizontal_edges, horizon_row, &e);
  out.features.reserve(out.doors.size());
  for (const DoorCandidate& d : out.doors)
    out.features.push_back(MeasureFeatures(d, e, verticals, horizontals));
  return out;
}

}  // namespace lintel
