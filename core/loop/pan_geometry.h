// Where a column of the image points and where it goes when the pan unit turns: the loop
// follows its tracks through a turn and aims the camera at a candidate with these.
#pragma once

#include <opencv2/core/types.hpp>

#include "core/laser/laser_model.h"

namespace lintel::loop {

constexpr int kPanAhead = 180;  // protocol degrees straight ahead; + turns left

// Bearing of image column u from the camera's axis, degrees, + left.
double ColumnBearing(const LaserModel& model, double u);
// The column at which a point seen at column u is seen after the camera turned left by
// turn_deg (a rotation about the vertical axis: exact, not a shift).
double TurnedColumn(const LaserModel& model, double u, double turn_deg);
// A box's columns after such a turn (rows unchanged).
cv::Rect2f TurnedBox(const LaserModel& model, const cv::Rect2f& box, double turn_deg);
// The larger bearing of the box's two sides, degrees (how near the edge of the view it is).
double OuterBearing(const LaserModel& model, const cv::Rect2f& box);

}  // namespace lintel::loop
