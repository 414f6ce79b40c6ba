// Scoring detections against YOLO labels: class 0 doors are ground truth, classes 2 and 3
// (cabinet and refrigerator doors) are hard negatives.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lintel {

struct LabelBox {
  int cls = 0;
  cv::Rect2f box;  // pixels
};

// Reads a YOLO label file for an image of `size`; nullopt with *error naming file and line.
std::optional<std::vector<LabelBox>> LoadYoloLabels(const std::string& path, cv::Size size,
                                                    std::string* error);

struct ImageScore {
  int doors = 0;  // class 0 boxes
  int detections = 0;
  int true_positives = 0;
  int false_positives = 0;
  int hard_negative_hits = 0;  // false positives overlapping a cabinet or fridge box
  std::vector<int> missed;     // indices of unmatched door boxes
  // Per detection, in the order given: the label it matched (-1: a false positive), and
  // whether that false positive is a hard-negative hit.
  std::vector<int> detection_label;
  std::vector<bool> detection_hard_negative;
};

// Matching rule: detections in score order (best first) each take the unmatched door box of
// highest IoU, if that IoU >= `min_iou`; one detection per door, the rest are false
// positives. A false positive with IoU >= `hard_negative_iou` against a class 2 or 3 box is a
// hard-negative hit (looser, since cabinet boxes are small and often side by side).
ImageScore ScoreImage(const std::vector<cv::Rect2f>& detections,
                      const std::vector<LabelBox>& labels, double min_iou,
                      double hard_negative_iou = 0.1);

}  // namespace lintel
