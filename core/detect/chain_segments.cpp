// Chain tracing with Douglas-Peucker splitting and least-squares end points.
#include "core/detect/chain_segments.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/util/angles.h"

namespace lintel {
namespace {

// Points of one chain in main-axis order: for vertical chains (u, v) = (y, x), for
// horizontal chains (u, v) = (x, y). The chain is a function v(u).
struct ChainPoint {
  int u;
  int v;
};

// The first column >= x in [x, end) whose byte is non-zero, or end: edge maps are mostly zero,
// so eight bytes are tested at a time.
inline int NextNonZero(const uint8_t* row, int x, int end) {
  while (x + 8 <= end) {
    uint64_t word;
    std::memcpy(&word, row + x, 8);
    if (word) break;
    x += 8;
  }
  while (x < end && !row[x]) ++x;
  return x;
}

// Least-squares v = c0 + c1 * u over pts[first, last].
void FitLine(const std::vector<ChainPoint>& pts, size_t first, size_t last, double* c0,
             double* c1) {
  double su = 0, sv = 0, suu = 0, suv = 0;
  const double n = static_cast<double>(last - first + 1);
  for (size_t i = first; i <= last; ++i) {
    su += pts[i].u;
    sv += pts[i].v;
    suu += double(pts[i].u) * pts[i].u;
    suv += double(pts[i].u) * pts[i].v;
  }
  const double den = n * suu - su * su;
  *c1 = den > 1e-9 ? (n * suv - su * sv) / den : 0.0;
  *c0 = (sv - *c1 * su) / n;
}

// Splits pts[first, last] recursively at the point furthest from the chord until every
// piece is straight within `tolerance`, and emits the pieces long enough to keep.
template <typename Emit>
void SplitAndEmit(const std::vector<ChainPoint>& pts, size_t first, size_t last, double tolerance,
                  double min_span, Emit&& emit) {
  if (last <= first || pts[last].u - pts[first].u < min_span) return;
  const double du = pts[last].u - pts[first].u;
  const double dv = pts[last].v - pts[first].v;
  const double norm = std::hypot(du, dv);
  double worst = 0;
  size_t worst_index = first;
  for (size_t i = first + 1; i < last; ++i) {
    const double d =
        std::abs(dv * (pts[i].u - pts[first].u) - du * (pts[i].v - pts[first].v)) / norm;
    if (d > worst) {
      worst = d;
      worst_index = i;
    }
  }
  if (worst > tolerance) {
    SplitAndEmit(pts, first, worst_index, tolerance, min_span, emit);
    SplitAndEmit(pts, worst_index, last, tolerance, min_span, emit);
    return;
  }
  double c0 = 0, c1 = 0;
  FitLine(pts, first, last, &c0, &c1);
  emit(pts[first].u, pts[last].u, c0, c1);
}

}  // namespace

Segments TraceVerticalSegments(const cv::Mat& edges, const ChainOptions& o) {
  CV_Assert(edges.type() == CV_8UC1);
  const int rows = edges.rows, cols = edges.cols;
  cv::Mat visited = cv::Mat::zeros(rows, cols, CV_8U);
  Segments out;
  std::vector<ChainPoint> chain;
  const double max_tan = std::tan(DegToRad(o.max_tilt_deg));
  for (int y0 = 0; y0 < rows; ++y0) {
    const uint8_t* e0 = edges.ptr<uint8_t>(y0);
    uint8_t* vis0 = visited.ptr<uint8_t>(y0);
    for (int x0 = NextNonZero(e0, 0, cols); x0 < cols; x0 = NextNonZero(e0, x0 + 1, cols)) {
      if (vis0[x0]) continue;
      vis0[x0] = 1;
      chain.clear();
      chain.push_back({y0, x0});
      int cx = x0, gap = 0;
      for (int y = y0 + 1; y < rows && gap <= o.max_gap; ++y) {
        const uint8_t* e = edges.ptr<uint8_t>(y);
        uint8_t* vis = visited.ptr<uint8_t>(y);
        int found = -1;
        for (const int dx : {0, -1, 1}) {
          const int x = cx + dx;
          if (x >= 0 && x < cols && e[x] && !vis[x] &&
              std::abs(x - x0) <= 1.0 + max_tan * (y - y0)) {
            found = x;
            break;
          }
        }
        if (found < 0) {
          ++gap;
          continue;
        }
        vis[found] = 1;
        cx = found;
        gap = 0;
        chain.push_back({y, cx});
      }
      if (chain.back().u - chain.front().u < o.min_length) continue;
      SplitAndEmit(chain, 0, chain.size() - 1, o.straightness, o.min_length,
                   [&](int top, int bottom, double c0, double c1) {
                     const float x_top = static_cast<float>(c0 + c1 * top);
                     const float x_bottom = static_cast<float>(c0 + c1 * bottom);
                     if (std::abs(x_top - x_bottom) > max_tan * (bottom - top) + 0.5) return;
                     out.push_back({{x_bottom, static_cast<float>(bottom)},
                                    {x_top, static_cast<float>(top)}});
                   });
    }
  }
  return out;
}

Segments TraceHorizontalSegments(const cv::Mat& edges, const ChainOptions& o) {
  CV_Assert(edges.type() == CV_8UC1);
  const int rows = o.row_limit < 0 ? edges.rows : std::min(o.row_limit, edges.rows);
  const int cols = edges.cols;
  // Column-major work on the transposed map (row x of `et` is column x of `edges`), so the
  // scan and the chain's steps to the right walk memory in order. Same order, same chains.
  cv::Mat et;
  cv::transpose(edges, et);
  cv::Mat visited = cv::Mat::zeros(cols, edges.rows, CV_8U);  // transposed too
  Segments out;
  std::vector<ChainPoint> chain;
  const int reach = std::max(1, static_cast<int>(std::ceil(o.max_slope)));
  // Scan column by column so each chain starts at its left end.
  for (int x0 = 0; x0 < cols; ++x0) {
    const uint8_t* e0 = et.ptr<uint8_t>(x0);
    uint8_t* vis0 = visited.ptr<uint8_t>(x0);
    for (int y0 = NextNonZero(e0, 0, rows); y0 < rows; y0 = NextNonZero(e0, y0 + 1, rows)) {
      if (vis0[y0]) continue;
      vis0[y0] = 1;
      chain.clear();
      chain.push_back({x0, y0});
      int cy = y0, gap = 0;
      double slope = 0;  // running estimate, rows per column
      for (int x = x0 + 1; x < cols && gap <= o.max_gap; ++x) {
        const uint8_t* e = et.ptr<uint8_t>(x);
        uint8_t* vis = visited.ptr<uint8_t>(x);
        const int predicted = static_cast<int>(std::lround(cy + slope * (gap + 1)));
        int found = -1;
        for (int k = 0; k <= 2 * reach && found < 0; ++k) {
          const int dy = (k & 1) ? -(k + 1) / 2 : k / 2;  // 0, -1, +1, -2, +2, ...
          const int y = predicted + dy;
          if (y < 0 || y >= rows || std::abs(y - cy) > reach * (gap + 1)) continue;
          if (e[y] && !vis[y]) found = y;
        }
        if (found < 0) {
          ++gap;
          continue;
        }
        vis[found] = 1;
        chain.push_back({x, found});
        cy = found;
        gap = 0;
        const size_t n = chain.size();
        if (n >= 5) {
          slope = double(chain[n - 1].v - chain[n - 5].v) / (chain[n - 1].u - chain[n - 5].u);
        }
      }
      if (chain.back().u - chain.front().u < o.min_length) continue;
      SplitAndEmit(
          chain, 0, chain.size() - 1, o.straightness, o.min_length,
          [&](int left, int right, double c0, double c1) {
            if (std::abs(c1) > o.max_slope) return;
            out.push_back({{static_cast<float>(left), static_cast<float>(c0 + c1 * left)},
                           {static_cast<float>(right), static_cast<float>(c0 + c1 * right)}});
          });
    }
  }
  return out;
}

}  // namespace lintel
