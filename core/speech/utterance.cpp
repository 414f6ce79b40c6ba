#include "core/speech/utterance.h"

#include <cmath>

#include "core/util/angles.h"

namespace lintel::speech {

namespace {
// Chair frame: x to the left, z ahead (m).
void Position(const Utterance& u, double now_s, double* x, double* z) {
  const double b = DegToRad(u.news.bearing_deg);
  *x = u.news.distance_m * std::sin(b);
  *z = u.news.distance_m * std::cos(b) - u.chair_speed * std::max(0.0, now_s - u.decided_s);
}
}  // namespace

DoorwayNews Utterance::NewsAt(double now_s) const {
  double x, z;
  Position(*this, now_s, &x, &z);
  DoorwayNews n = news;
  n.distance_m = std::hypot(x, z);
  n.bearing_deg = RadToDeg(std::atan2(x, z));
  return n;
}

bool Utterance::PassedBy(double now_s) const {
  if (!doorway) return false;
  double x, z;
  Position(*this, now_s, &x, &z);
  return z <= 0;
}

}  // namespace lintel::speech
