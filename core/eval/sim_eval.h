// Scoring detections against the synthetic world's ground truth. A doorway must be found
// when most of it is in view; one partly in view, and a junction, may be found without
// penalty; a detection on a trap is a trap hit, which verification must drive to zero.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/sim/truth.h"

namespace lintel {

struct SimScoreRules {
  double min_iou = 0.3;            // detection vs the opening's bbox
  double trap_iou = 0.1;           // an unmatched detection this close to a trap is a trap hit
  double required_visible = 0.8;   // doorways at least this visible must be detected
  double required_height_px = 60;  // ... at least this tall in the image
  double required_width_px = 20;   // ... and this wide (a side door far ahead is a sliver)
};

struct SimFrameScore {
  int required = 0;  // doorways that must be found
  int detections = 0;
  int true_positives = 0;    // required doorways found
  int optional_matches = 0;  // detections on partly visible doorways or junctions
  int false_positives = 0;   // everything else, trap hits included
  int trap_hits = 0;
  std::vector<int> detection_object;  // per detection: index into truth.objects, or -1
  std::vector<int> missed;            // indices into truth.objects
  std::map<std::string, int> trap_hits_by_type;
};

// A doorway that must be found in this frame (visible enough, large enough).
bool Required(const sim::ObjectTruth& object, const SimScoreRules& rules);

SimFrameScore ScoreSimFrame(const std::vector<cv::Rect2f>& detections, const sim::FrameTruth& truth,
                            const SimScoreRules& rules);

struct SimEvalSummary {
  int frames = 0, required = 0, detections = 0, true_positives = 0, optional_matches = 0;
  int false_positives = 0, trap_hits = 0;
  std::map<std::string, int> trap_hits_by_type;
  std::map<std::string, int> trap_frames_in_view;  // frames in which each trap type was seen
  void Add(const SimFrameScore& s, const sim::FrameTruth& truth);
  double Recall() const { return required ? double(true_positives) / required : 0.0; }
  double Precision() const {
    const int counted = detections - optional_matches;
    return counted > 0 ? double(true_positives) / counted : 0.0;
  }
};

}  // namespace lintel
