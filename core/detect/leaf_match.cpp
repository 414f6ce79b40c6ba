// Jamb pairs whose in-between is darker than the wall beside them.
#include "core/detect/leaf_match.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/detect/box_sum.h"
#include "core/detect/coverage_match.h"

namespace lintel {
namespace {

// Mean over [x0, x1) x [y0, y1) clipped to the image; -1 when nothing is left.
double BoxMean(const cv::Mat& integral, double x0, double y0, double x1, double y1) {
  return SumOver(integral, x0, y0, x1, y1).MeanOr(-1);
}

float Top(const Segment& s) { return std::min(s.a.y, s.b.y); }
float Bottom(const Segment& s) { return std::max(s.a.y, s.b.y); }
float MidX(const Segment& s) { return 0.5f * (s.a.x + s.b.x); }

}  // namespace

LeafOptions LeafOptionsFor(const DetectorParams& p, int rows) {
  auto px = [&](double px240) { return ScaledPx(p.geometry, px240, rows); };
  LeafOptions o;
  o.min_height = px(p.leaf.min_height);
  o.min_width = px(p.leaf.min_width);
  o.max_width = px(p.leaf.max_width);
  o.min_aspect = p.leaf.min_aspect;
  o.max_aspect = p.leaf.max_aspect;
  o.min_overlap = p.leaf.min_overlap;
  o.min_jamb_ratio = p.leaf.min_jamb_ratio;
  o.min_contrast = p.leaf.min_contrast;
  o.nms_iou = p.match.nms_iou;
  if (p.leaf.spans_horizon) {
    o.horizon_row = rows / 2.0;
    o.horizon_margin = px(p.leaf.horizon_margin);
  }
  return o;
}

double LeafLevels::Contrast() const {
  const double wall = std::max(left_wall, right_wall);
  if (wall <= 0) return -1;
  return (wall - leaf) / wall;
}

bool LeafLevels::NoBrighterThanEitherWall() const {
  for (const double wall : {left_wall, right_wall})
    if (wall >= 0 && leaf > wall) return false;
  return true;
}

LeafLevels MeasureLeaf(const cv::Mat& integral, const Segment& l, const Segment& r,
                       double wall_strip) {
  LeafLevels out;
  const double y0 = std::max(Top(l), Top(r)), y1 = std::min(Bottom(l), Bottom(r));
  const double xl = MidX(l), xr = MidX(r), w = xr - xl;
  // Inset from the jambs by an eighth of the width (at least a pixel): the casing and the
  // edge's own blur are neither leaf nor wall.
  const double inset = std::max(1.0, w / 8);
  out.leaf = BoxMean(integral, xl + inset, y0, xr - inset, y1);
  const double strip = std::max(2.0, w * wall_strip);
  const double gap = std::max(1.0, w / 8);
  // A strip cut by the frame edge still counts when a quarter of it is in the image: a far
  // end framed by walls near the edge is measured against the wall that is there.
  const double need = std::max(2.0, strip / 4);
  const double cols = integral.cols - 1;
  if (xl - gap - need >= 0)
    out.left_wall = BoxMean(integral, std::max(0.0, xl - gap - strip), y0, xl - gap, y1);
  if (xr + gap + need <= cols)
    out.right_wall = BoxMean(integral, xr + gap, y0, std::min(cols, xr + gap + strip), y1);
  return out;
}

const char* ToString(LeafGate gate) {
  switch (gate) {
    case LeafGate::kPasses:
      return "passes";
    case LeafGate::kMinWidth:
      return "min_width";
    case LeafGate::kMaxWidth:
      return "max_width";
    case LeafGate::kMinHeight:
      return "min_height";
    case LeafGate::kOverlap:
      return "overlap";
    case LeafGate::kJambRatio:
      return "jamb_ratio";
    case LeafGate::kHorizon:
      return "horizon";
    case LeafGate::kMinAspect:
      return "min_aspect";
    case LeafGate::kMaxAspect:
      return "max_aspect";
    case LeafGate::kContrast:
      return "contrast";
    case LeafGate::kBrighter:
      return "brighter";
  }
  return "?";
}

LeafGate JudgeLeaf(const cv::Mat& integral, const Segment& l, const Segment& r,
                   const LeafOptions& o, DoorCandidate* out) {
  const double w = MidX(r) - MidX(l);
  if (w < o.min_width) return LeafGate::kMinWidth;
  if (w > o.max_width) return LeafGate::kMaxWidth;
  const double hl = Bottom(l) - Top(l), hr = Bottom(r) - Top(r);
  const double overlap = std::min(Bottom(l), Bottom(r)) - std::max(Top(l), Top(r));
  const double shorter = std::min(hl, hr);
  if (shorter < o.min_height) return LeafGate::kMinHeight;
  if (overlap < o.min_overlap * shorter) return LeafGate::kOverlap;
  if (shorter < o.min_jamb_ratio * std::max(hl, hr)) return LeafGate::kJambRatio;
  if (o.horizon_row >= 0 && (std::max(Top(l), Top(r)) > o.horizon_row - o.horizon_margin ||
                             std::min(Bottom(l), Bottom(r)) < o.horizon_row + o.horizon_margin))
    return LeafGate::kHorizon;
  DoorCandidate d;
  d.cue = DoorCandidate::Cue::kLeaf;
  d.left_jamb = {{l.a.x, Bottom(l)}, {l.b.x, Top(l)}};
  d.right_jamb = {{r.a.x, Bottom(r)}, {r.b.x, Top(r)}};
  d.lintel = {d.left_jamb.b, d.right_jamb.b};
  d.bbox = CandidateBox(d);
  const double aspect = d.bbox.height / std::max(1.f, d.bbox.width);
  if (aspect < o.min_aspect) return LeafGate::kMinAspect;
  if (aspect > o.max_aspect) return LeafGate::kMaxAspect;
  const LeafLevels levels = MeasureLeaf(integral, d.left_jamb, d.right_jamb, o.wall_strip);
  const double contrast = levels.Contrast();
  if (contrast < o.min_contrast) return LeafGate::kContrast;
  if (!levels.NoBrighterThanEitherWall()) return LeafGate::kBrighter;
  d.score = float(contrast);
  if (out) *out = d;
  return LeafGate::kPasses;
}

DoorCandidates FindLeaves(const cv::Mat& integral, const Segments& jambs, const LeafOptions& o) {
  Segments sorted = jambs;
  std::sort(sorted.begin(), sorted.end(),
            [](const Segment& a, const Segment& b) { return MidX(a) < MidX(b); });
  DoorCandidates out;
  for (size_t i = 0; i < sorted.size(); ++i)
    for (size_t j = i + 1; j < sorted.size(); ++j) {
      DoorCandidate d;
      const LeafGate gate = JudgeLeaf(integral, sorted[i], sorted[j], o, &d);
      if (gate == LeafGate::kMaxWidth) break;  // sorted: every later jamb is farther
      if (gate == LeafGate::kPasses) out.push_back(d);
    }
  std::stable_sort(out.begin(), out.end(), [](const DoorCandidate& a, const DoorCandidate& b) {
    return a.score > b.score;
  });
  return SuppressOverlaps(std::move(out), o.nms_iou);
}

}  // namespace lintel
