// Human-readable lines for frames of the synthetic world scored against its ground truth.
#pragma once

#include <cstdio>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/eval/sim_eval.h"

namespace lintel {

// "frame  30  2.00 s  z 2.10 m | found door 2 (left, single, ajar) IoU 0.74 | missed ..."
std::string SimFrameLine(const sim::FrameTruth& truth, const SimFrameScore& score,
                         const std::vector<cv::Rect2f>& detections);
void PrintSimSummary(std::FILE* out, const std::string& source, const SimEvalSummary& summary,
                     const SimScoreRules& rules);
// The frame with ground truth drawn: required doorways green, optional ones and junctions
// cyan, traps grey; detections yellow when they match a doorway, red otherwise.
cv::Mat DrawSimTruth(const cv::Mat& frame, const sim::FrameTruth& truth, const SimFrameScore& score,
                     const std::vector<cv::Rect2f>& detections);

}  // namespace lintel
