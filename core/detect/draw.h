// Drawing of stage results for the runner's composites (and, later, the GUI panes).
#pragma once

#include <opencv2/core.hpp>

#include "core/detect/pipeline.h"

namespace lintel {

// Each segment its own colour, on the grey edge image (working resolution).
cv::Mat DrawLines(const FrameResult& result);
// Candidates filled over the frame, outlined with their jambs and lintel (frame resolution).
cv::Mat DrawDoors(const cv::Mat& frame, const FrameResult& result);
// The thesis's composite: frame on the left, lines top right, doors bottom right.
cv::Mat DrawComposite(const cv::Mat& frame, const FrameResult& result);

}  // namespace lintel
