#include "core/loop/retry_policy.h"

#include <algorithm>
#include <cmath>

namespace lintel::loop {

namespace {
// Facing walls meet at 180 deg; two sides of one wall at 0. Between, a corner or a junction.
constexpr double kFacingWallsDeg = 150;
}  // namespace

bool WeakRefusal(const Verification& v, const LoopParams& p) {
  if (v.verified || v.distance_m <= 0 || v.distance_m > p.announce_max_m) return false;
  return v.distance_m >= p.far_m || v.outcome == VerifyOutcome::kFewReturns ||
         v.outcome == VerifyOutcome::kTooFar;
}

bool SpansCorridor(const Verification& v) {
  return v.outcome == VerifyOutcome::kNotOneWall && v.walls_angle_deg > kFacingWallsDeg;
}

void NoteRefusal(Track* track, const Verification& v, const LoopParams& p) {
  const bool weak = WeakRefusal(v, p);
  track->failures = weak ? std::max(track->failures, 1) : track->failures + 1;
  track->weak_m = weak ? v.distance_m : 0;
}

double RetryWait(const Track& track, const LoopParams& p) {
  double wait = p.reverify_s * double(1 << std::clamp(track.failures - 1, 0, 5));
  if (track.weak_m > 0 && p.retry_nearer > 0 && p.chair_speed > 0)
    wait = std::min(wait, p.retry_nearer * track.weak_m / p.chair_speed);
  return wait;
}

float ColumnsInside(const cv::Rect2f& box, const cv::Rect2f& span) {
  const float inside = std::min(box.x + box.width, span.x + span.width) - std::max(box.x, span.x);
  return std::max(0.f, inside) / std::max(1.f, box.width);
}

std::optional<cv::Rect2f> NearestOverSameRows(const cv::Rect2f& box,
                                              const std::vector<cv::Rect2f>& boxes) {
  std::optional<cv::Rect2f> best;
  float best_dx = std::max(box.width, 40.f);
  for (const cv::Rect2f& d : boxes) {
    const float rows = std::min(d.y + d.height, box.y + box.height) - std::max(d.y, box.y);
    if (rows < 0.5f * std::min(d.height, box.height)) continue;
    const float dx = std::abs((d.x + d.width / 2) - (box.x + box.width / 2));
    if (dx <= best_dx) best_dx = dx, best = d;
  }
  return best;
}

}  // namespace lintel::loop
