#include "core/laser/verify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/util/angles.h"

namespace lintel {
namespace {

std::string Fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), f, a, b);
  return buf;
}

// Weighted total-least-squares line through points [first, last].
WallSegment FitLine(const RangeProfile& r, int first, int last) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double wsum = 0;
  for (int i = first; i <= last; ++i) {
    const RangePoint& p = r.points[size_t(i)];
    const double w = 1.0 / std::max(1e-6, p.sigma * p.sigma);
    mean += w * Eigen::Vector2d(p.x, p.z);
    wsum += w;
  }
  mean /= wsum;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i = first; i <= last; ++i) {
    const RangePoint& p = r.points[size_t(i)];
    const double w = 1.0 / std::max(1e-6, p.sigma * p.sigma);
    const Eigen::Vector2d d = Eigen::Vector2d(p.x, p.z) - mean;
    cov += w * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d n = eig.eigenvectors().col(0);  // smallest eigenvalue: the normal
  double c = -n.dot(mean);
  if (c < 0) n = -n, c = -c;  // the camera (origin) on the positive side
  WallSegment s;
  s.first = first;
  s.last = last;
  s.a = n.x();
  s.b = n.y();
  s.c = c;
  auto project = [&](const RangePoint& p) {
    const double d = s.a * p.x + s.b * p.z + s.c;
    return cv::Point2d(p.x - d * s.a, p.z - d * s.b);
  };
  s.p0 = project(r.points[size_t(first)]);
  s.p1 = project(r.points[size_t(last)]);
  return s;
}

double Distance(const WallSegment& s, double x, double z) { return s.a * x + s.b * z + s.c; }

void Split(const RangeProfile& r, int first, int last, double tol,
           std::vector<std::pair<int, int>>* out) {
  if (last - first < 3) {
    out->push_back({first, last});
    return;
  }
  const RangePoint &a = r.points[size_t(first)], &b = r.points[size_t(last)];
  const cv::Point2d d(b.x - a.x, b.z - a.z);
  const double len = std::max(1e-9, cv::norm(d));
  int worst = -1;
  double worst_d = 0;
  for (int i = first + 1; i < last; ++i) {
    const RangePoint& p = r.points[size_t(i)];
    const double dist = std::abs(d.x * (p.z - a.z) - d.y * (p.x - a.x)) / len;
    if (dist - p.sigma > worst_d) worst_d = dist - p.sigma, worst = i;
  }
  if (worst < 0 || worst_d <= tol) {
    out->push_back({first, last});
    return;
  }
  Split(r, first, worst, tol, out);
  Split(r, worst, last, tol, out);
}

}  // namespace

RangeProfile ToRange(const StripeProfile& stripe, const LaserModel& model, double row_sigma_px) {
  RangeProfile r;
  r.width = int(stripe.row.size());
  r.column_status.resize(stripe.status.size());
  for (size_t x = 0; x < stripe.row.size(); ++x) {
    r.column_status[x] = int(stripe.status[x]);
    if (stripe.status[x] != StripeStatus::kFound) continue;
    const auto p = model.Point(double(x), stripe.row[x]);
    if (!p) continue;
    r.points.push_back(
        {int(x), (*p)[0], (*p)[1], std::abs(model.DepthPerRow(stripe.row[x])) * row_sigma_px});
  }
  return r;
}

std::vector<WallSegment> SplitAndMerge(const RangeProfile& r, double tol, double jump) {
  std::vector<WallSegment> out;
  const int n = int(r.points.size());
  int start = 0;
  for (int i = 1; i <= n; ++i) {
    // Runs end at missing columns and at jumps in range.
    const bool end = i == n || r.points[size_t(i)].column - r.points[size_t(i - 1)].column > 3 ||
                     std::hypot(r.points[size_t(i)].x - r.points[size_t(i - 1)].x,
                                r.points[size_t(i)].z - r.points[size_t(i - 1)].z) > jump;
    if (!end) continue;
    std::vector<std::pair<int, int>> pieces;
    if (i - 1 - start >= 3) Split(r, start, i - 1, tol, &pieces);
    // Merge neighbours that turned out collinear, then fit.
    std::vector<WallSegment> run;
    for (const auto& [a, b] : pieces) {
      if (b - a < 3) continue;
      WallSegment s = FitLine(r, a, b);
      if (!run.empty() && run.back().last >= a - 1) {
        const WallSegment merged = FitLine(r, run.back().first, b);
        bool ok = true;
        for (int k = merged.first; k <= merged.last && ok; ++k)
          ok = std::abs(Distance(merged, r.points[size_t(k)].x, r.points[size_t(k)].z)) <=
               tol + r.points[size_t(k)].sigma;
        if (ok) {
          run.back() = merged;
          continue;
        }
      }
      run.push_back(s);
    }
    out.insert(out.end(), run.begin(), run.end());
    start = i;
  }
  return out;
}

const char* OutcomeName(VerifyOutcome outcome) {
  switch (outcome) {
    case VerifyOutcome::kVerified:
      return "verified";
    case VerifyOutcome::kFlushThrough:
      return "the wall runs through it";
    case VerifyOutcome::kNoWall:
      return "no wall beside it";
    case VerifyOutcome::kNotOneWall:
      return "the sides are not one wall";
    case VerifyOutcome::kTooFar:
      return "too far to verify";
    case VerifyOutcome::kWidth:
      return "width outside the limits";
    case VerifyOutcome::kFewReturns:
      return "too few laser returns inside";
    case VerifyOutcome::kInFront:
      return "a surface in front of the wall";
    case VerifyOutcome::kFlush:
      return "flush with the wall";
  }
  return "?";
}

Verification VerifyOpening(const RangeProfile& r, const std::vector<WallSegment>& walls, double u0,
                           double u1, const VerifyParams& p, const LaserModel& model) {
  Verification v;
  const double w = std::max(1.0, u1 - u0);
  auto col = [&](int i) { return r.points[size_t(i)].column; };
  // A wall that runs straight through the candidate and on past both its sides: nothing
  // opens there.
  for (const WallSegment& s : walls) {
    if (col(s.first) < u0 - 0.1 * w && col(s.last) > u1 + 0.1 * w &&
        s.Length() >= p.wall_min_length) {
      v.outcome = VerifyOutcome::kFlushThrough;
      v.reason = "flush: the wall runs straight through it (a painted door, a stripe or a board)";
      return v;
    }
  }
  // Wall candidates each side; the pair that forms one wall wins (an open leaf or a room's
  // side wall seen through the opening can also start next to a jamb).
  std::vector<const WallSegment*> lefts, rights;
  for (const WallSegment& s : walls) {
    if (s.Length() < p.wall_min_length) continue;
    if (col(s.first) < u0 && col(s.last) <= u0 + 0.3 * w) lefts.push_back(&s);
    if (col(s.last) > u1 && col(s.first) >= u1 - 0.3 * w) rights.push_back(&s);
  }
  if (lefts.empty() || rights.empty()) {
    v.outcome = VerifyOutcome::kNoWall;
    v.reason = std::string(lefts.empty() && rights.empty() ? "no wall on either side"
                           : lefts.empty()                 ? "no wall on the left"
                                                           : "no wall on the right") +
               " of it (a door on display, an open space or glass)";
    return v;
  }
  const WallSegment* left = nullptr;
  const WallSegment* right = nullptr;
  double angle = 1e9, offset = 1e9, best = 1e9;
  for (const WallSegment* l : lefts) {
    for (const WallSegment* r2 : rights) {
      const double a_deg = RadToDeg(std::acos(std::clamp(l->a * r2->a + l->b * r2->b, -1.0, 1.0)));
      // Offset where it matters, at the opening: each side's inner end against the other's line.
      const double off = std::max(std::abs(Distance(*l, r2->p0.x, r2->p0.y)),
                                  std::abs(Distance(*r2, l->p1.x, l->p1.y)));
      const double score = a_deg / p.max_angle_deg + off / p.max_offset +
                           0.01 * (std::abs(col(l->last) - u0) + std::abs(col(r2->first) - u1)) / w;
      if (score < best) best = score, left = l, right = r2, angle = a_deg, offset = off;
    }
  }
  v.walls_angle_deg = angle;
  if (angle > p.max_angle_deg || offset > p.max_offset) {
    v.outcome = VerifyOutcome::kNotOneWall;
    v.reason = Fmt("the walls left and right are not one wall (%.1f deg apart, %.2f m offset)",
                   angle, offset);
    return v;
  }
  // One wall line through both sides; the opening runs between the sides' inner ends.
  std::vector<int> idx;
  RangeProfile both;
  for (int i = left->first; i <= left->last; ++i) both.points.push_back(r.points[size_t(i)]);
  for (int i = right->first; i <= right->last; ++i) both.points.push_back(r.points[size_t(i)]);
  const WallSegment wall = FitLine(both, 0, int(both.points.size()) - 1);
  auto along = [&](double x, double z) {
    return -wall.b * x + wall.a * z;
  };  // position on the line
  // Segmentation may leave a side's last few wall points (the moulding at the jamb) on a
  // neighbouring segment: extend each side along the wall line while points stay on it.
  int li = left->last, ri = right->first;
  // On the line means the moulding (in front) or the wall face, not the reveal behind it.
  auto on_line = [&](int i) {
    const RangePoint& q = r.points[size_t(i)];
    const double d = Distance(wall, q.x, q.z);
    return d <= p.split_tolerance + q.sigma && d >= -0.01;
  };
  while (li + 1 < ri && on_line(li + 1)) ++li;
  while (ri - 1 > li && on_line(ri - 1)) --ri;
  const RangePoint& le = r.points[size_t(li)];
  const RangePoint& rs = r.points[size_t(ri)];
  double s0 = along(le.x, le.z), s1 = along(rs.x, rs.z);
  // The jamb lies between a wall end's column and the next column, whose ray already passes
  // into the opening: take the middle of the two on the wall line (half a column's error
  // instead of a whole one).
  auto on_wall = [&](int column) {
    // Points of the laser plane seen in a column satisfy x = k (z cos(theta) + b sin(theta)).
    const double k = (column - model.cx) / model.fx;
    const double ox = k * model.baseline * std::sin(model.theta), dx = k * std::cos(model.theta);
    // (ox + dx z, z) on the line a x + b z + c = 0.
    const double den = wall.a * dx + wall.b;
    if (std::abs(den) < 1e-9) return std::nan("");
    const double z = -(wall.c + wall.a * ox) / den;
    return along(ox + dx * z, z);
  };
  // Only where the next column's ray really went past the jamb into the opening (its return
  // lies well behind the wall); a reveal seen obliquely already marks the edge.
  auto deep = [&](int i) {
    return i > li && i < ri &&
           Distance(wall, r.points[size_t(i)].x, r.points[size_t(i)].z) < -p.min_setback;
  };
  const double e0 = on_wall(col(li) + 1), e1 = on_wall(col(ri) - 1);
  if (deep(li + 1) && std::isfinite(e0) && std::abs(e0 - s0) < 0.1) s0 = (s0 + e0) / 2;
  if (deep(ri - 1) && std::isfinite(e1) && std::abs(e1 - s1) < 0.1) s1 = (s1 + e1) / 2;
  v.width_m = std::abs(s1 - s0);
  const double sm = (s0 + s1) / 2;
  const cv::Point2d mid(-wall.b * sm - wall.a * wall.c, wall.a * sm - wall.b * wall.c);
  v.distance_m = std::hypot(mid.x, mid.y);
  v.bearing_deg = RadToDeg(std::atan2(-mid.x, mid.y));
  if (v.distance_m > p.max_range) {
    v.outcome = VerifyOutcome::kTooFar;
    v.reason =
        Fmt("too far to verify (%.1f m; verify.max_range %.1f m)", v.distance_m, p.max_range);
    return v;
  }
  if (v.width_m < p.min_width || v.width_m > p.max_width) {
    v.outcome = VerifyOutcome::kWidth;
    v.reason = Fmt("the opening is %.2f m wide, outside ", v.width_m) +
               Fmt("%.2f to %.2f m", p.min_width, p.max_width);
    return v;
  }
  // What lies in the gap: behind the wall line (negative) is an opening.
  std::vector<double> depth;
  int ambiguous = 0;
  for (int i = li + 1; i < ri; ++i)
    depth.push_back(Distance(wall, r.points[size_t(i)].x, r.points[size_t(i)].z));
  const int c0 = col(li), c1 = col(ri);
  for (int c = c0 + 1; c < c1; ++c)
    ambiguous += r.column_status[size_t(c)] == int(StripeStatus::kAmbiguous);
  const double coverage = c1 - c0 > 1 ? double(depth.size()) / (c1 - c0 - 1) : 0;
  if (coverage < p.min_coverage) {
    v.outcome = VerifyOutcome::kFewReturns;
    v.reason =
        Fmt("too few laser returns inside the opening (%.0f%% of its columns", 100 * coverage) +
        (ambiguous ? Fmt("; %.0f with two peaks: glass or a reflection)", ambiguous)
                   : std::string(")"));
    return v;
  }
  std::sort(depth.begin(), depth.end());
  const double median = depth[depth.size() / 2];
  const double in_front =
      double(std::count_if(depth.begin(), depth.end(), [&](double d) { return d > p.min_proud; })) /
      double(depth.size());
  v.behind_m = -median;
  if (in_front > 0.3) {
    v.outcome = VerifyOutcome::kInFront;
    v.reason = Fmt("a surface stands %.2f m in front of the wall (furniture such as a cabinet)",
                   depth.back());
    return v;
  }
  if (-median < p.min_setback) {
    v.outcome = VerifyOutcome::kFlush;
    v.reason = Fmt("flush with the wall (%.3f m): no opening, a painted door or a board", -median);
    return v;
  }
  v.verified = true;
  v.outcome = VerifyOutcome::kVerified;
  v.reason = Fmt("opening %.2f m wide, ", v.width_m) +
             (v.behind_m > 0.5 ? Fmt("open: returns %.2f m behind the wall", v.behind_m)
                               : Fmt("closed: leaf %.2f m behind the wall", v.behind_m));
  return v;
}

}  // namespace lintel
