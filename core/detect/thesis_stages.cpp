// Faithful port of the thesis's segment stages; comments mark where the original misbehaves.
#include "core/detect/thesis_stages.h"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/detect/thesis_seq.h"

namespace lintel {
namespace {

using Line = std::array<cv::Point, 2>;  // a CvPoint[2] element of the thesis's sequences
constexpr int kBot = 0, kTop = 1, kLeft = 0, kRight = 1;

Segment ToSegment(const Line& l) { return {cv::Point2f(l[0]), cv::Point2f(l[1])}; }
Line ToLine(const Segment& s) {
  return {cv::Point(cvRound(s.a.x), cvRound(s.a.y)), cv::Point(cvRound(s.b.x), cvRound(s.b.y))};
}

float HorizontalSlope(const Line& l) {
  const float dx = static_cast<float>(std::abs(l[kLeft].x - l[kRight].x));
  if (dx <= 2) return 1000.f;  // the thesis's guard against near-vertical lines
  return static_cast<float>(std::abs(l[kLeft].y - l[kRight].y)) / dx;
}

}  // namespace

HoughLines HoughSegments(const cv::Mat& edges, int min_votes, double min_length, double max_gap) {
  HoughLines lines;
  cv::HoughLinesP(edges, lines, 1, CV_PI / 180, min_votes, min_length, max_gap);
  return lines;
}

VerticalStage ThesisVerticals(const HoughLines& hough, int max_drift, int hgap, int vgap,
                              int max_top_row, bool lowest_top_bug) {
  std::vector<Line> items;
  items.reserve(hough.size());
  for (const cv::Vec4i& l : hough) items.push_back({cv::Point(l[0], l[1]), cv::Point(l[2], l[3])});
  SeqModel<Line> seq(std::move(items));

  // detectVerticalLines: drop non-vertical lines, put the bottom point first. The global
  // `line` pointer is left at the last slot visited; mergeVerticalLines later reads it.
  size_t stale = 0;
  bool have_stale = false;
  for (size_t i = 0; i < seq.size(); ++i) {
    stale = seq.Address(i);
    have_stale = true;
    Line& l = seq[i];
    if (std::abs(l[kTop].x - l[kBot].x) > max_drift) {
      seq.Remove(i);
      --i;
    } else if (l[kTop].y > l[kBot].y) {
      std::swap(l[kBot], l[kTop]);
    }
  }
  VerticalStage out;
  for (const Line& l : seq.Items()) out.raw.push_back(ToSegment(l));
  if (seq.size() < 2) {  // the thesis returns before merging or filtering
    out.merged = out.raw;
    return out;
  }

  seq.Sort([](const Line& a, const Line& b) { return a[kTop].x < b[kTop].x; });
  for (size_t i = 1; i < seq.size(); ++i) {
    Line& prev = seq[i - 1];
    Line& cur = seq[i];
    if (std::abs(cur[kTop].x - prev[kTop].x) > hgap) continue;
    if (prev[kTop].y < cur[kTop].y) {  // left line is higher
      if (cur[kBot].y <= prev[kBot].y) {
        seq.Remove(i);
        --i;
      } else if (cur[kTop].y - prev[kBot].y <= vgap) {
        prev[kBot].y = cur[kBot].y;  // x of the joined end is not updated (thesis)
        seq.Remove(i);
        --i;
      }
    } else if (prev[kTop].y == cur[kTop].y) {
      if (prev[kBot].y < cur[kBot].y) {
        seq.Remove(i - 1);
      } else {
        seq.Remove(i);
      }
      --i;
    } else {  // right line is higher
      if (prev[kBot].y <= cur[kBot].y) {
        seq.Remove(i - 1);
        --i;
      } else if (prev[kTop].y - cur[kBot].y <= vgap) {
        cur[kBot].y = prev[kBot].y;
        seq.Remove(i - 1);
        --i;
      }
    }
  }

  int lowest_top = -1;
  for (size_t i = 0; i < seq.size(); ++i) {
    const Line& cur = seq[i];
    if (cur[kTop].y > max_top_row) {
      seq.Remove(i);
      --i;
    } else if (cur[kTop].y > lowest_top) {
      // Thesis defect: `lowestTop = line[TOP].y` reads the stale pointer, not curLine.
      lowest_top = (lowest_top_bug && have_stale) ? seq.AtAddress(stale)[kTop].y : cur[kTop].y;
    }
  }
  out.lowest_top = lowest_top;
  for (const Line& l : seq.Items()) out.merged.push_back(ToSegment(l));
  return out;
}

Segments ThesisHorizontalFilter(const HoughLines& hough, double max_slope) {
  Segments out;
  for (const cv::Vec4i& v : hough) {
    Line l = {cv::Point(v[0], v[1]), cv::Point(v[2], v[3])};
    if (HorizontalSlope(l) > static_cast<float>(max_slope)) continue;
    if (l[kLeft].x > l[kRight].x) std::swap(l[kLeft], l[kRight]);
    out.push_back(ToSegment(l));
  }
  return out;
}

Segments ThesisHorizontalMerge(const Segments& raw, int hgap, int vgap) {
  std::vector<Line> lines;
  for (const Segment& s : raw) lines.push_back(ToLine(s));
  if (lines.size() < 2) return raw;
  std::stable_sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) {
    const int dy = a[kLeft].y - b[kLeft].y;
    return dy ? dy < 0 : a[kLeft].x < b[kLeft].x;
  });
  auto erase = [&](size_t i) { lines.erase(lines.begin() + static_cast<long>(i)); };
  for (size_t i = 1; i < lines.size(); ++i) {
    Line& prev = lines[i - 1];
    Line& cur = lines[i];
    // Only the left ends' rows are compared, so lines of different slope can be joined.
    if (std::abs(cur[kLeft].y - prev[kLeft].y) > vgap) continue;
    if (prev[kRight].x > cur[kRight].x) {  // top line is rightmost
      if (cur[kLeft].x >= prev[kLeft].x) {
        erase(i);
        --i;
      } else if (prev[kLeft].x - cur[kRight].x <= hgap) {
        prev[kLeft] = cur[kLeft];
        erase(i);
        --i;
      }
    } else if (prev[kRight].x == cur[kRight].x) {
      erase(prev[kLeft].x > cur[kLeft].x ? i - 1 : i);
      --i;
    } else {  // bottom line is rightmost
      if (prev[kLeft].x >= cur[kLeft].x) {
        erase(i - 1);
        --i;
      } else if (cur[kLeft].x - prev[kRight].x <= hgap) {
        cur[kLeft] = prev[kLeft];
        erase(i - 1);
        --i;
      }
    }
  }
  Segments out;
  for (const Line& l : lines) out.push_back(ToSegment(l));
  return out;
}

DoorCandidates ThesisMatch(const Segments& verticals, const Segments& horizontals,
                           double corner_distance, double min_separation) {
  DoorCandidates doors;
  if (horizontals.empty() || verticals.size() < 2) return doors;
  Segments lintels = horizontals;
  std::stable_sort(lintels.begin(), lintels.end(),
                   [](const Segment& a, const Segment& b) { return a.a.x < b.a.x; });
  auto close = [&](cv::Point2f p, cv::Point2f q) { return cv::norm(p - q) < corner_distance; };
  size_t left_index = 0;
  for (const Segment& lintel : lintels) {
    for (size_t j = left_index; j < verticals.size(); ++j) {
      const Segment& left = verticals[j];
      if (close(left.b, lintel.a)) {
        for (size_t k = j + 1; k < verticals.size(); ++k) {
          const Segment& right = verticals[k];
          if (close(right.b, lintel.b)) {
            if (std::abs(left.b.x - right.b.x) > min_separation) {
              DoorCandidate door{left, right, lintel, {}, 1.f, {}};
              doors.push_back(door);
              break;
            }
          } else if (lintel.b.x < right.b.x) {
            break;
          }
        }
        break;  // only the first fitting left jamb is tried for this lintel
      } else if (left.b.x < lintel.a.x) {
        ++left_index;
      } else {
        break;
      }
    }
  }
  return doors;
}

}  // namespace lintel
