// The runner's JSON line for one frame; coordinates in the source image's pixels.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/detect/pipeline.h"

namespace lintel {

struct SourceScale {
  double x = 1.0;  // frame x -> source x
  double y = 1.0;
};

// {"source", "frame", "width", "height", "doors": [{"bbox", "left_jamb", "right_jamb",
//  "lintel", "score", "score_parts", "cue": "lintel"|"leaf"}], "timings_ms": {...}};
// width/height are the source image's.
nlohmann::json FrameResultJson(const FrameResult& result, const std::string& source, int frame,
                               const std::string& name, const SourceScale& scale);

// {"jamb_length", "straightness", "coverage", "corners", "edges", "aspect"[, "border"]}.
nlohmann::json ScorePartsJson(const ScoreParts& parts);

// Door boxes in source pixels, best first (shared by the JSON writer and the evaluation).
std::vector<cv::Rect2f> DoorBoxesInSource(const FrameResult& result, const SourceScale& scale);

}  // namespace lintel
