#include "core/eval/sim_eval.h"

#include <algorithm>

#include "core/detect/coverage_match.h"

namespace lintel {

bool Required(const sim::ObjectTruth& o, const SimScoreRules& r) {
  return o.kind == sim::ObjectKind::kDoor && o.visible_fraction >= r.required_visible &&
         o.bbox.height >= r.required_height_px && o.bbox.width >= r.required_width_px;
}

SimFrameScore ScoreSimFrame(const std::vector<cv::Rect2f>& detections, const sim::FrameTruth& truth,
                            const SimScoreRules& rules) {
  SimFrameScore s;
  s.detections = static_cast<int>(detections.size());
  s.detection_object.assign(detections.size(), -1);
  const auto& objects = truth.objects;
  std::vector<bool> taken(objects.size(), false);
  for (size_t i = 0; i < objects.size(); ++i)
    if (Required(objects[i], rules)) ++s.required;
  // Detections in order (the detector ranks them) each take the free doorway or junction of
  // highest IoU.
  for (size_t d = 0; d < detections.size(); ++d) {
    const cv::Rect2f& box = detections[d];
    int best = -1;
    double best_iou = rules.min_iou;
    for (size_t i = 0; i < objects.size(); ++i) {
      if (taken[i] || objects[i].kind == sim::ObjectKind::kTrap || !objects[i].Seen()) continue;
      const double iou = IoU(box, cv::Rect2f(objects[i].bbox));
      if (iou >= best_iou) best_iou = iou, best = static_cast<int>(i);
    }
    if (best >= 0) {
      taken[best] = true;
      s.detection_object[d] = best;
      if (Required(objects[best], rules))
        ++s.true_positives;
      else
        ++s.optional_matches;
      continue;
    }
    ++s.false_positives;
    double trap_iou = rules.trap_iou;
    int trap = -1;
    for (size_t i = 0; i < objects.size(); ++i) {
      if (objects[i].kind != sim::ObjectKind::kTrap || !objects[i].Seen()) continue;
      const double iou = IoU(box, cv::Rect2f(objects[i].bbox));
      if (iou >= trap_iou) trap_iou = iou, trap = static_cast<int>(i);
    }
    if (trap >= 0) {
      ++s.trap_hits;
      ++s.trap_hits_by_type[objects[trap].type];
      s.detection_object[d] = trap;
    }
  }
  for (size_t i = 0; i < objects.size(); ++i)
    if (Required(objects[i], rules) && !taken[i]) s.missed.push_back(static_cast<int>(i));
  return s;
}

void SimEvalSummary::Add(const SimFrameScore& s, const sim::FrameTruth& truth) {
  ++frames;
  required += s.required;
  detections += s.detections;
  true_positives += s.true_positives;
  optional_matches += s.optional_matches;
  false_positives += s.false_positives;
  trap_hits += s.trap_hits;
  for (const auto& [type, n] : s.trap_hits_by_type) trap_hits_by_type[type] += n;
  std::map<std::string, bool> seen;
  for (const sim::ObjectTruth& o : truth.objects)
    if (o.kind == sim::ObjectKind::kTrap && o.Seen()) seen[o.type] = true;
  for (const auto& [type, yes] : seen) ++trap_frames_in_view[type];
}

}  // namespace lintel
