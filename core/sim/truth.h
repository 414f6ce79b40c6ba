// Ground truth for one rendered frame: where every doorway, junction and trap is in the
// image and in the world, and the true laser return in every image column.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/camera.h"
#include "core/sim/world.h"

namespace lintel::sim {

struct ObjectTruth {
  ObjectKind kind = ObjectKind::kDoor;
  int index = 0;      // into the scene's doors / junctions / traps
  std::string label;  // "door 2 (left, single, ajar)"
  std::string type;   // door: single/double/elevator; trap: cabinet, glass_wall, ...
  std::string wall;   // left, right, end, or free (a door unit on display)
  // Image pixels of the opening's corners as seen (may lie outside the frame); jambs run
  // bottom to top, the lintel left to right.
  cv::Point2d left_bottom, left_top, right_bottom, right_top;
  cv::Rect2d bbox;              // of the projected opening, clipped to the frame; empty if unseen
  double visible_fraction = 0;  // of the opening's area: in the frame and not hidden
  double distance_m = 0;        // horizontal, camera centre to the opening's centre
  double bearing_deg = 0;       // from the camera's forward direction, positive to the left
  double width_m = 0;

  bool Seen() const { return bbox.width > 0 && bbox.height > 0 && visible_fraction > 0; }
};

// The laser return per image column: NaN where the column has none.
struct LaserTruth {
  std::vector<float> row;  // sub-pixel row of the stripe's centre
  std::vector<float> z_m;  // distance along the laser plane's forward axis
  std::vector<float> x_m;  // lateral, positive to the right
};

struct FrameTruth {
  int frame = 0;
  ChairPose chair;
  RigState rig;
  std::vector<ObjectTruth> objects;
  LaserTruth laser;  // filled while the laser is on

  bool operator==(const FrameTruth&) const;
};

nlohmann::json TruthToJson(const FrameTruth& truth);
// nullopt with *error when the JSON is not a truth record.
std::optional<FrameTruth> TruthFromJson(const nlohmann::json& j, std::string* error);

}  // namespace lintel::sim
