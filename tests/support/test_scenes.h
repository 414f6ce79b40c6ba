// Drawn test scenes with known jambs and lintel, in frame pixels.
#pragma once

#include <opencv2/core.hpp>

namespace lintel::test {

struct DrawnDoor {
  cv::Mat frame;                                               // 640x480 BGR
  cv::Point2f left_top, left_bottom, right_top, right_bottom;  // frame pixels (inner edges)
};

// A dark doorway (frontal, or with the right jamb shorter as in perspective when `lintel_dy`
// is non-zero) on a lighter wall, with mild noise.
DrawnDoor DrawDoor(int x0 = 220, int x1 = 420, int top = 90, int bottom = 440, int lintel_dy = 0);

}  // namespace lintel::test
