#include "core/loop/pan_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/util/angles.h"

namespace lintel::loop {

namespace {}

double ColumnBearing(const LaserModel& model, double u) {
  return RadToDeg(std::atan2(model.cx - u, model.fx));
}

double TurnedColumn(const LaserModel& model, double u, double turn_deg) {
  return model.cx - model.fx * std::tan(DegToRad(ColumnBearing(model, u) - turn_deg));
}

cv::Rect2f TurnedBox(const LaserModel& model, const cv::Rect2f& box, double turn_deg) {
  const double x0 = TurnedColumn(model, box.x, turn_deg),
               x1 = TurnedColumn(model, box.x + box.width, turn_deg);
  return {float(x0), box.y, float(x1 - x0), box.height};
}

double OuterBearing(const LaserModel& model, const cv::Rect2f& box) {
  return std::max(std::abs(ColumnBearing(model, box.x)),
                  std::abs(ColumnBearing(model, box.x + box.width)));
}

}  // namespace lintel::loop
