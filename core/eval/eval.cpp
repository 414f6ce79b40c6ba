// YOLO label parsing and greedy IoU matching.
#include "core/eval/eval.h"

#include <fstream>
#include <sstream>

#include "core/detect/coverage_match.h"
#include "core/util/json_read.h"

namespace lintel {

std::optional<std::vector<LabelBox>> LoadYoloLabels(const std::string& path, cv::Size size,
                                                    std::string* error) {
  // A label file is a few lines: bounded, so a link to /dev/zero or a huge file is refused at
  // once, and a directory is an error, not "no doors".
  constexpr size_t kMaxLabelBytes = 1u << 20;
  std::string text;
  if (!ReadFileBounded(path, kMaxLabelBytes, &text, error, "label file")) return std::nullopt;
  if (text.find('\0') != std::string::npos) {
    *error = path + ": not a text file (it holds NUL bytes)";
    return std::nullopt;
  }
  std::istringstream in(text);
  std::vector<LabelBox> boxes;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    int cls = -1;
    double cx = 0, cy = 0, w = 0, h = 0;
    std::string extra;
    // Widths and heights are fractions of the image too: 4e75 is not a box (found by fuzzing:
    // it overflowed to an infinite pixel width).
    if (!(fields >> cls >> cx >> cy >> w >> h) || (fields >> extra) || cls < 0 || w < 0 || h < 0 ||
        w > 1.01 || h > 1.01 || cx < -0.01 || cx > 1.01 || cy < -0.01 || cy > 1.01) {
      *error = path + ":" + std::to_string(number) +
               ": expected '<class> <x_center> <y_center> <width> <height>' normalised to 0..1";
      return std::nullopt;
    }
    boxes.push_back(
        {cls, cv::Rect2f(static_cast<float>((cx - w / 2) * size.width),
                         static_cast<float>((cy - h / 2) * size.height),
                         static_cast<float>(w * size.width), static_cast<float>(h * size.height))});
  }
  return boxes;
}

ImageScore ScoreImage(const std::vector<cv::Rect2f>& detections,
                      const std::vector<LabelBox>& labels, double min_iou,
                      double hard_negative_iou) {
  ImageScore s;
  std::vector<bool> taken(labels.size(), false);
  for (const LabelBox& l : labels) s.doors += l.cls == 0;
  s.detections = static_cast<int>(detections.size());
  s.detection_label.assign(detections.size(), -1);
  s.detection_hard_negative.assign(detections.size(), false);
  for (size_t d = 0; d < detections.size(); ++d) {
    const cv::Rect2f& det = detections[d];
    int best = -1;
    float best_iou = static_cast<float>(min_iou);
    for (size_t i = 0; i < labels.size(); ++i) {
      if (labels[i].cls != 0 || taken[i]) continue;
      const float iou = IoU(det, labels[i].box);
      if (iou >= best_iou) {
        best_iou = iou;
        best = static_cast<int>(i);
      }
    }
    if (best >= 0) {
      taken[static_cast<size_t>(best)] = true;
      s.detection_label[d] = best;
      ++s.true_positives;
      continue;
    }
    ++s.false_positives;
    for (const LabelBox& l : labels) {
      if ((l.cls == 2 || l.cls == 3) && IoU(det, l.box) >= hard_negative_iou) {
        ++s.hard_negative_hits;
        s.detection_hard_negative[d] = true;
        break;
      }
    }
  }
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].cls == 0 && !taken[i]) s.missed.push_back(static_cast<int>(i));
  }
  return s;
}

}  // namespace lintel
