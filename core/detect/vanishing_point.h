// The corridor's vanishing point from the lintel stage's segments. Above the horizon the
// ceiling's edges, the door tops of side doors and their lintels seen at a slant all lie on
// lines through it; on the left wall they fall towards it, on the right wall they rise. It
// tells the corridor's continuation (a "doorway" whose jambs stand on opposite walls and
// whose box holds the vanishing point) from a side door, and it moves with the camera's yaw,
// so what the laser learnt about the corridor's end follows a swaying or turning camera.
// A pure function over segments: no image is read.
#pragma once

#include <optional>

#include "core/detect/types.h"

namespace lintel {

struct VanishingPoint {
  cv::Point2f point;  // working-image pixels (may lie outside the image)
  float support = 0;  // summed length of the segments through it, working px
  int falling = 0;    // segments through it that fall towards it (y grows with x)
  int rising = 0;     // and that rise towards it
};

// nullopt when no point is supported by segments of both slopes (no corridor in view: a
// door seen head-on, a wall, a frame of a panned camera that looks at one wall).
std::optional<VanishingPoint> FindVanishingPoint(const Segments& segments, cv::Size working);

}  // namespace lintel
