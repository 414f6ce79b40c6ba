#include "core/loop/duty_window.h"

namespace lintel::loop {

double MaxDuty(const std::vector<std::pair<double, double>>& spans, double window_s) {
  if (window_s <= 0) return 0;
  double best = 0;
  for (const auto& [a, b] : spans) {
    for (const double w0 : {a, b - window_s})
      best = std::max(best, OnTimeIn(spans, w0, w0 + window_s) / window_s);
  }
  return best;
}

}  // namespace lintel::loop
