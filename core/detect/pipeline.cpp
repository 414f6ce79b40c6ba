// Wires the stages together and times each one.
#include "core/detect/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/detect/candidate_score.h"
#include "core/detect/chain_segments.h"
#include "core/detect/collinear_merge.h"
#include "core/detect/coverage_match.h"
#include "core/detect/door_features.h"
#include "core/detect/door_model.h"
#include "core/detect/edges.h"
#include "core/detect/leaf_match.h"
#include "core/detect/preprocess.h"
#include "core/detect/thesis_stages.h"
#include "core/detect/vanishing_point.h"

namespace lintel {
namespace {

class StageTimer {
 public:
  explicit StageTimer(FrameResult* result) : result_(result), last_(Clock::now()) {}
  void Lap(const char* stage) {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    result_->timings.push_back({stage, ms});
    result_->total_ms += ms;
    last_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  FrameResult* result_;
  Clock::time_point last_;
};

}  // namespace

const std::vector<const char*>& StageNames() {
  static const std::vector<const char*> names = {
      "preprocess",       "vertical_edges",      "vertical_segments", "vertical_merge",
      "horizontal_edges", "horizontal_segments", "horizontal_merge",  "match"};
  return names;
}

FrameResult DetectDoorways(const cv::Mat& frame, const DetectorParams& p) {
  const auto start = std::chrono::steady_clock::now();
  cv::Mat working = Preprocess(frame);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return DetectInWorking(working, frame.size(), p, ms);
}

namespace {

// Doorway leaves between jamb pairs join the lintel-matched candidates (a leaf overlapping one
// of them is the same doorway and is dropped); lintel-matched candidates whose inside differs
// from the wall beside them too little, either way, are dropped first.
void AddLeaves(FrameResult& r, const DetectorParams& p) {
  const int rows = r.working.rows;
  LeafOptions o = LeafOptionsFor(p, rows);
  if (p.leaf.spans_horizon && p.leaf.horizon_from_vp) {
    const auto vp = FindVanishingPoint(r.merged_horizontal, r.working.size());
    if (vp && vp->point.y >= 0.1 * rows && vp->point.y <= 0.9 * rows) o.horizon_row = vp->point.y;
  }
  cv::Mat integral;  // one per frame, for the filter and the leaves alike
  cv::integral(r.working, integral, CV_64F);
  if (p.leaf.filter_contrast > -1) {
    // Only a candidate with wall in view on both sides is told by contrast: a door at the frame
    // edge, or filling the frame, has one wall or none to compare with (five such doors of the
    // door photos were lost when one wall was enough).
    std::erase_if(r.doors, [&](const DoorCandidate& d) {
      const LeafLevels levels = MeasureLeaf(integral, d.left_jamb, d.right_jamb, o.wall_strip);
      const bool both_walls = levels.left_wall >= 0 && levels.right_wall >= 0;
      return both_walls && std::abs(levels.Contrast()) < p.leaf.filter_contrast;
    });
  }
  for (DoorCandidate& leaf : FindLeaves(integral, r.merged_vertical, o)) {
    const bool known = std::any_of(r.doors.begin(), r.doors.end(), [&](const DoorCandidate& d) {
      return IoU(d.bbox, leaf.bbox) > o.nms_iou;
    });
    if (!known) r.doors.push_back(leaf);
  }
}

// The trained scorer's way: every plausible jamb pair, measured and scored by the model, the
// overlapping ones suppressed (the best kept), the unlikely ones dropped.
void ScoreByModel(FrameResult& r, const DetectorParams& p) {
  const DoorModel& model = *p.score.model;
  MeasuredCandidates c = ModelCandidates(r, p);
  DoorCandidates scored;
  for (size_t i = 0; i < c.doors.size(); ++i) {
    const float s = model.Score(c.features[i]);
    if (s < model.threshold || s < p.score.min) continue;
    c.doors[i].score = s;
    scored.push_back(c.doors[i]);
  }
  r.doors = SuppressModelOverlaps(std::move(scored));
}

}  // namespace

MeasuredCandidates ModelCandidates(const FrameResult& r, const DetectorParams& p) {
  const auto vp = FindVanishingPoint(r.merged_horizontal, r.working.size());
  return MeasureCandidates(r.working, r.vertical_edges, r.horizontal_edges, r.merged_vertical,
                           r.merged_horizontal, vp ? vp->point.y : -1,
                           ModelPairOptions(p, r.working.rows));
}

PairOptions ModelPairOptions(const DetectorParams& p, int rows) {
  PairOptions o;
  o.min_height = ScaledPx(p.geometry, 30, rows);
  o.min_width = ScaledPx(p.geometry, 4, rows);
  return o;
}

DoorCandidates SuppressModelOverlaps(DoorCandidates doors) {
  std::stable_sort(doors.begin(), doors.end(), [](const DoorCandidate& a, const DoorCandidate& b) {
    return a.score > b.score;
  });
  DoorCandidates kept;
  for (const DoorCandidate& d : doors) {
    bool covered = false;
    for (const DoorCandidate& k : kept) {
      const float inter = (d.bbox & k.bbox).area();
      // The same doorway twice (its leaf and its casing, or half of it): overlapping, or
      // mostly inside the better one.
      if (IoU(d.bbox, k.bbox) > 0.3f || inter > 0.7f * std::min(d.bbox.area(), k.bbox.area())) {
        covered = true;
        break;
      }
    }
    if (!covered) kept.push_back(d);
  }
  return kept;
}

FrameResult DetectInWorking(const cv::Mat& working, cv::Size frame_size, const DetectorParams& p,
                            double preprocess_ms) {
  FrameResult r;
  r.frame_size = frame_size;
  r.timings.push_back({"preprocess", preprocess_ms});
  r.total_ms = preprocess_ms;
  StageTimer timer(&r);

  r.working = Brighten(working, p.geometry.gain_to_mean, p.geometry.max_gain);
  r.working_to_frame = static_cast<double>(frame_size.width) / r.working.cols;
  const int rows = r.working.rows;
  auto px = [&](double px240) { return ScaledPx(p.geometry, px240, rows); };
  auto ipx = [&](double px240) { return static_cast<int>(std::lround(px(px240))); };

  Gradients gradients;
  const bool need_gradients = p.vertical.edge_op == VerticalEdgeOp::kSobelX ||
                              p.horizontal.edge_op == HorizontalEdgeOp::kSobelY;
  if (need_gradients) gradients = ComputeGradients(r.working);
  r.vertical_edges = VerticalEdges(r.working, need_gradients ? &gradients : nullptr, p.vertical);
  timer.Lap("vertical_edges");

  HoughLines vertical_hough;
  if (p.vertical.extractor == Extractor::kHough) {
    vertical_hough = HoughSegments(r.vertical_edges, p.vertical.hough_min_votes,
                                   px(p.vertical.min_length), px(p.vertical.max_gap));
  } else {
    ChainOptions o;
    o.min_length = px(p.vertical.min_length);
    o.max_gap = ipx(p.vertical.max_gap);
    o.max_tilt_deg = p.vertical.max_tilt_deg;
    r.raw_vertical = TraceVerticalSegments(r.vertical_edges, o);
  }
  timer.Lap("vertical_segments");

  if (p.vmerge.method == MergeMethod::kThesis || p.vertical.extractor == Extractor::kHough) {
    // The thesis filters and merges in one pass over its sequence (see ThesisVerticals).
    if (p.vertical.extractor == Extractor::kChain) {
      for (const Segment& s : r.raw_vertical) {
        vertical_hough.emplace_back(cvRound(s.a.x), cvRound(s.a.y), cvRound(s.b.x), cvRound(s.b.y));
      }
    }
    VerticalStage v =
        ThesisVerticals(vertical_hough, ipx(p.vertical.max_x_drift), ipx(p.vmerge.hgap),
                        ipx(p.vmerge.vgap), ipx(p.vmerge.max_top_row), p.vmerge.thesis_lowest_top);
    if (p.vmerge.method == MergeMethod::kCollinear) {
      v.merged = MergeVerticalCollinear(v.raw, px(p.vmerge.hgap), px(p.vmerge.vgap));
    }
    r.raw_vertical = std::move(v.raw);
    r.merged_vertical = std::move(v.merged);
    r.lowest_top = v.lowest_top;
  } else {
    r.merged_vertical =
        MergeVerticalCollinear(r.raw_vertical, px(p.vmerge.hgap), px(p.vmerge.vgap));
  }
  // The collinear merge has no top filter of its own (the thesis merge applies it inside).
  if (p.vmerge.method == MergeMethod::kCollinear) {
    // Drop jambs whose top is too low for a doorway, then the lowest remaining top.
    const float max_top = static_cast<float>(px(p.vmerge.max_top_row));
    Segments kept;
    r.lowest_top = -1;
    for (const Segment& s : r.merged_vertical) {
      if (s.b.y > max_top) continue;
      kept.push_back(s);
      r.lowest_top = std::max(r.lowest_top, static_cast<int>(std::lround(s.b.y)));
    }
    r.merged_vertical = std::move(kept);
  }
  timer.Lap("vertical_merge");

  // Lintels are only searched for when a doorway is possible (two jambs), above the jambs.
  if (r.merged_vertical.size() >= 2) {
    if (p.vmerge.thesis_lowest_top) {
      const int cap = ipx(p.vmerge.max_top_row);
      r.horizontal_rows = (cap > r.lowest_top && r.lowest_top > 0) ? r.lowest_top : cap;
    } else {
      r.horizontal_rows = r.lowest_top + ipx(p.horizontal.roi_margin) + 1;
    }
    r.horizontal_rows = std::clamp(r.horizontal_rows, 0, rows);
    // One row beyond the search region so non-maximum suppression sees its neighbours; the
    // trained scorer also reads the floor line, so it takes the whole frame.
    r.horizontal_edges = HorizontalEdges(r.working, need_gradients ? &gradients : nullptr,
                                         p.horizontal, p.score.model ? -1 : r.horizontal_rows + 1);
    timer.Lap("horizontal_edges");

    if (p.horizontal.extractor == Extractor::kHough) {
      const HoughLines lines = HoughSegments(
          r.horizontal_edges(cv::Rect(0, 0, r.working.cols, r.horizontal_rows)),
          p.horizontal.hough_min_votes, px(p.horizontal.min_length), px(p.horizontal.max_gap));
      r.raw_horizontal = ThesisHorizontalFilter(lines, p.horizontal.max_slope);
    } else {
      ChainOptions o;
      o.min_length = px(p.horizontal.min_length);
      o.max_gap = ipx(p.horizontal.max_gap);
      o.max_slope = p.horizontal.max_slope;
      o.row_limit = r.horizontal_rows;
      r.raw_horizontal = TraceHorizontalSegments(r.horizontal_edges, o);
    }
    timer.Lap("horizontal_segments");

    r.merged_horizontal =
        p.hmerge.method == MergeMethod::kThesis
            ? ThesisHorizontalMerge(r.raw_horizontal, ipx(p.hmerge.hgap), ipx(p.hmerge.vgap))
            : MergeHorizontalCollinear(r.raw_horizontal, px(p.hmerge.hgap), px(p.hmerge.vgap));
    timer.Lap("horizontal_merge");

    if (p.score.model) {
      ScoreByModel(r, p);
      timer.Lap("match");
      return r;
    }
    if (p.match.method == MatchMethod::kThesis) {
      r.doors = ThesisMatch(r.merged_vertical, r.merged_horizontal, px(p.match.corner_distance),
                            px(p.match.min_jamb_separation));
      for (DoorCandidate& d : r.doors) d.bbox = CandidateBox(d);
      r.doors = SuppressOverlaps(std::move(r.doors), p.match.nms_iou);
    } else {
      r.doors = MatchByCoverage(r.merged_vertical, r.merged_horizontal,
                                CoverageOptionsFor(p, rows, r.working.cols));
    }
    if (p.leaf.enabled) AddLeaves(r, p);
    // The survivors are scored from their evidence and ranked by it; the threshold comes
    // last, so a higher one keeps a prefix of the same ranked list and the precision-recall
    // curve over score.min is exactly what each threshold gives.
    ScoreCandidates(&r.doors, r.vertical_edges, r.horizontal_edges, px(p.match.corner_distance),
                    p.score);
    std::stable_sort(
        r.doors.begin(), r.doors.end(),
        [](const DoorCandidate& a, const DoorCandidate& b) { return a.score > b.score; });
    std::erase_if(r.doors, [&](const DoorCandidate& d) { return d.score < p.score.min; });
    timer.Lap("match");
  } else {
    for (const char* stage :
         {"horizontal_edges", "horizontal_segments", "horizontal_merge", "match"}) {
      timer.Lap(stage);
    }
  }
  return r;
}

}  // namespace lintel
