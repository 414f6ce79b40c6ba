// A small generated corridor clip: the embedded default input of `lintel --no-gui`, and a
// scene with known doorways for tests. (The full synthetic world is core/sim, a later stage.)
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace lintel {

class DemoCorridor {
 public:
  // 640x480 frames, a 60 degree horizontal field of view, camera 1.1 m above the floor,
  // moving 0.06 m per frame (0.9 m/s at 15 fps) down a 2.2 m wide corridor.
  int FrameCount() const { return 90; }
  cv::Mat Render(int frame) const;
  // Image boxes (frame pixels) of the doorway openings fully in front of the camera.
  std::vector<cv::Rect2f> DoorBoxes(int frame) const;
};

}  // namespace lintel
