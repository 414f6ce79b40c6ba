#include "app/cli/sim_report.h"

#include <opencv2/imgproc.hpp>

#include "core/detect/coverage_match.h"

namespace lintel {
namespace {

std::string Fmt(const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, a);
  return buf;
}

}  // namespace

std::string SimFrameLine(const sim::FrameTruth& truth, const SimFrameScore& score,
                         const std::vector<cv::Rect2f>& detections) {
  char head[96];
  std::snprintf(head, sizeof(head), "frame %4d  %6.2f s  z %5.2f m", truth.frame,
                truth.chair.time_s, truth.chair.z);
  std::string line = head;
  std::string found, other;
  int false_positives = 0;
  for (size_t d = 0; d < detections.size(); ++d) {
    const int o = score.detection_object[d];
    if (o >= 0 && truth.objects[o].kind != sim::ObjectKind::kTrap) {
      const sim::ObjectTruth& t = truth.objects[o];
      found += (found.empty() ? "" : ", ") + t.label +
               Fmt(" IoU %.2f", IoU(detections[d], cv::Rect2f(t.bbox))) +
               Fmt(" at %.1f m", t.distance_m);
    } else if (o >= 0) {
      other += (other.empty() ? "" : ", ") + std::string("on ") + truth.objects[o].label;
      ++false_positives;
    } else {
      ++false_positives;
    }
  }
  if (!found.empty()) line += " | found " + found;
  if (!score.missed.empty()) {
    line += " | missed ";
    for (size_t i = 0; i < score.missed.size(); ++i) {
      const sim::ObjectTruth& t = truth.objects[score.missed[i]];
      line += (i ? ", " : "") + t.label + Fmt(" at %.1f m", t.distance_m);
    }
  }
  if (false_positives) {
    line += " | " + std::to_string(false_positives) + " false";
    if (!other.empty()) line += " (" + other + ")";
  }
  if (found.empty() && score.missed.empty() && !false_positives) line += " | nothing to find";
  return line;
}

void PrintSimSummary(std::FILE* out, const std::string& source, const SimEvalSummary& s,
                     const SimScoreRules& rules) {
  std::fprintf(out, "%s: %d frames  doorways to find %d  found %d  detections %d\n", source.c_str(),
               s.frames, s.required, s.true_positives, s.detections);
  std::fprintf(out, "recall %.3f  precision %.3f  false positives/frame %.3f  trap hits %d\n",
               s.Recall(), s.Precision(), s.frames ? double(s.false_positives) / s.frames : 0.0,
               s.trap_hits);
  for (const auto& [type, frames] : s.trap_frames_in_view) {
    const auto it = s.trap_hits_by_type.find(type);
    std::fprintf(out, "  trap %-15s in view in %4d frames, hit %4d times\n", type.c_str(), frames,
                 it == s.trap_hits_by_type.end() ? 0 : it->second);
  }
  std::fprintf(
      out,
      "(a doorway must be found when >= %.0f%% visible and at least %.0f x %.0f px; match: "
      "IoU >= %.2f; trap hit: a false positive with IoU >= %.2f on a trap)\n",
      rules.required_visible * 100, rules.required_width_px, rules.required_height_px,
      rules.min_iou, rules.trap_iou);
}

cv::Mat DrawSimTruth(const cv::Mat& frame, const sim::FrameTruth& truth, const SimFrameScore& score,
                     const std::vector<cv::Rect2f>& detections) {
  cv::Mat out = frame.clone();
  std::vector<bool> missed(truth.objects.size(), false);
  for (int m : score.missed) missed[m] = true;
  for (size_t i = 0; i < truth.objects.size(); ++i) {
    const sim::ObjectTruth& o = truth.objects[i];
    if (!o.Seen()) continue;
    const cv::Scalar colour = o.kind == sim::ObjectKind::kTrap       ? cv::Scalar(170, 170, 170)
                              : o.kind == sim::ObjectKind::kJunction ? cv::Scalar(200, 200, 0)
                              : missed[i]                            ? cv::Scalar(0, 140, 255)
                                                                     : cv::Scalar(0, 200, 0);
    cv::rectangle(out, cv::Rect(o.bbox), colour, 1);
  }
  for (size_t d = 0; d < detections.size(); ++d) {
    const int o = score.detection_object[d];
    const bool good = o >= 0 && truth.objects[o].kind != sim::ObjectKind::kTrap;
    cv::rectangle(out, cv::Rect(detections[d]),
                  good ? cv::Scalar(0, 255, 255) : cv::Scalar(0, 0, 255), 2);
  }
  return out;
}

}  // namespace lintel
