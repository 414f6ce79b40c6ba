// The candidate score: each doorway candidate is rated from the evidence the edge images
// hold for it, so detections can be ranked and one threshold (score.min) trades recall for
// precision. The evidence is measured afresh from the edge images along the candidate's
// lines, not taken from the matcher, so thesis and coverage matching are scored alike.
#pragma once

#include <opencv2/core.hpp>

#include "core/detect/types.h"
#include "core/params/params.h"

namespace lintel {

// Measures `door`'s evidence. Edge images are the pipeline's (8-bit, 0 = no edge); an empty
// horizontal image gives no lintel evidence. `corner_px` is match.corner_distance in working
// pixels. `image_cols` tells a border jamb (x = 0 or cols - 1) from a seen one.
ScoreParts MeasureEvidence(const DoorCandidate& door, const cv::Mat& vertical_edges,
                           const cv::Mat& horizontal_edges, double corner_px,
                           const ScoreParams& params);

// The weighted mean of the parts (weights relative; all zero gives the plain mean), times
// score.border_factor for a border candidate. In [0, 1].
float CombineScore(const ScoreParts& parts, const ScoreParams& params);

// Measures and scores every candidate in place.
void ScoreCandidates(DoorCandidates* doors, const cv::Mat& vertical_edges,
                     const cv::Mat& horizontal_edges, double corner_px, const ScoreParams& params);

}  // namespace lintel
