// Evidence sampling along a candidate's jambs and lintel.
#include "core/detect/candidate_score.h"

#include <algorithm>
#include <cmath>

namespace lintel {
namespace {

constexpr int kSearchPx = 2;  // working px either side of the line searched for the edge

struct LineEvidence {
  int samples = 0;
  int hits = 0;                       // samples with an edge within kSearchPx
  int close_hits = 0;                 // ... within 1 px
  double strength = 0;                // sum of the strongest edge value per hit
  int first_hit = -1, last_hit = -1;  // sample indices
};

// Walks from `from` to `to` one pixel at a time and looks across the line (along x for a
// vertical line, along y for a horizontal one) for the strongest edge pixel.
LineEvidence Sample(const cv::Mat& edges, cv::Point2f from, cv::Point2f to, bool across_x) {
  LineEvidence e;
  if (edges.empty()) return e;
  const double length = cv::norm(to - from);
  const int n = std::max(1, static_cast<int>(std::lround(length)));
  e.samples = n + 1;
  for (int i = 0; i <= n; ++i) {
    const cv::Point2f p = from + (to - from) * (static_cast<float>(i) / static_cast<float>(n));
    const int cx = static_cast<int>(std::lround(p.x)), cy = static_cast<int>(std::lround(p.y));
    int best = 0, best_off = 0;
    for (int off = -kSearchPx; off <= kSearchPx; ++off) {
      const int x = across_x ? cx + off : cx, y = across_x ? cy : cy + off;
      if (x < 0 || y < 0 || x >= edges.cols || y >= edges.rows) continue;
      const int v = edges.at<uchar>(y, x);
      if (v > best || (v == best && v > 0 && std::abs(off) < std::abs(best_off))) {
        best = v;
        best_off = off;
      }
    }
    if (best == 0) continue;
    ++e.hits;
    e.close_hits += std::abs(best_off) <= 1;
    e.strength += best;
    if (e.first_hit < 0) e.first_hit = i;
    e.last_hit = i;
  }
  return e;
}

bool IsBorder(const Segment& s, int cols) {
  return (s.a.x <= 0.f && s.b.x <= 0.f) ||
         (s.a.x >= static_cast<float>(cols - 1) && s.b.x >= static_cast<float>(cols - 1));
}

float Clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

}  // namespace

ScoreParts MeasureEvidence(const DoorCandidate& door, const cv::Mat& vertical_edges,
                           const cv::Mat& horizontal_edges, double corner_px,
                           const ScoreParams& params) {
  ScoreParts parts;
  const int cols = vertical_edges.cols;
  const double height = std::max(1.f, door.bbox.height);
  double strength = 0;
  int hits = 0;
  double length = 0, straight = 0;
  int jambs = 0;
  for (const Segment* jamb : {&door.left_jamb, &door.right_jamb}) {
    if (IsBorder(*jamb, cols)) {
      parts.border = true;
      continue;
    }
    const LineEvidence e = Sample(vertical_edges, jamb->a, jamb->b, /*across_x=*/true);
    ++jambs;
    length += std::min(1.0, jamb->Length() / height);
    straight += e.samples ? double(e.close_hits) / e.samples : 0.0;
    strength += e.strength;
    hits += e.hits;
  }
  if (jambs > 0) {
    parts.jamb_length = Clamp01(length / jambs);
    parts.straightness = Clamp01(straight / jambs);
  }
  const LineEvidence lintel =
      Sample(horizontal_edges, door.lintel.a, door.lintel.b, /*across_x=*/false);
  if (lintel.samples > 0) {
    parts.coverage = Clamp01(double(lintel.hits) / lintel.samples);
    if (lintel.hits > 0 && corner_px > 0) {
      // Samples are about one working pixel apart.
      const double gap = (lintel.first_hit + (lintel.samples - 1 - lintel.last_hit)) / 2.0;
      parts.corners = Clamp01(1.0 - gap / corner_px);
    }
    strength += lintel.strength;
    hits += lintel.hits;
  }
  if (hits > 0) parts.edges = Clamp01(strength / hits / std::max(1.0, params.edge_full));
  const double aspect = door.bbox.height / std::max(1.f, door.bbox.width);
  if (aspect > 0 && params.aspect_ideal > 0) {
    parts.aspect = Clamp01(1.0 - std::abs(std::log(aspect / params.aspect_ideal)) / std::log(3.0));
  }
  return parts;
}

float CombineScore(const ScoreParts& parts, const ScoreParams& p) {
  const double w[] = {p.w_jamb_length, p.w_straightness, p.w_coverage,
                      p.w_corners,     p.w_edges,        p.w_aspect};
  const double v[] = {parts.jamb_length, parts.straightness, parts.coverage,
                      parts.corners,     parts.edges,        parts.aspect};
  double sum = 0, weights = 0;
  for (int i = 0; i < 6; ++i) {
    sum += std::max(0.0, w[i]) * v[i];
    weights += std::max(0.0, w[i]);
  }
  double score = weights > 0 ? sum / weights : (v[0] + v[1] + v[2] + v[3] + v[4] + v[5]) / 6;
  if (parts.border) score *= std::clamp(p.border_factor, 0.0, 1.0);
  return Clamp01(score);
}

void ScoreCandidates(DoorCandidates* doors, const cv::Mat& vertical_edges,
                     const cv::Mat& horizontal_edges, double corner_px, const ScoreParams& params) {
  for (DoorCandidate& d : *doors) {
    d.parts = MeasureEvidence(d, vertical_edges, horizontal_edges, corner_px, params);
    d.score = CombineScore(d.parts, params);
  }
}

}  // namespace lintel
