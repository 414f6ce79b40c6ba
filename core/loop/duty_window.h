// The laser's on-time in a window of time, one way for the loop (the duty it is about to
// spend, from what it commanded) and for the laser account (the worst window of a run, from
// what the controller reported). Spans are [on, off) in seconds of one clock.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

namespace lintel::loop {

// Seconds of the spans inside [from, to).
template <typename Spans>
double OnTimeIn(const Spans& spans, double from, double to) {
  double on = 0;
  for (const auto& [a, b] : spans) on += std::max(0.0, std::min(b, to) - std::max(a, from));
  return on;
}

// The largest share of any window of `window_s` that the spans cover (0 for no window).
// The on-time in a window is piecewise linear in its start, so its maximum is at a window
// that starts or ends at a span's edge: exactly those are tried.
double MaxDuty(const std::vector<std::pair<double, double>>& spans, double window_s);

}  // namespace lintel::loop
