// Laser on-time from the controller's reports, with the lease bounding what is not known.
#include "core/loop/laser_account.h"

#include <algorithm>

namespace lintel::loop {

LaserAccount::LaserAccount(double start_s, double lease_s, double window_s)
    : lease_s_(lease_s), window_s_(window_s), end_s_(start_s) {}

void LaserAccount::Observe(double now_s, bool link_ok, std::optional<bool> reported_on) {
  end_s_ = std::max(end_s_, now_s);
  bool on_now;
  if (link_ok && reported_on) {
    last_known_on_ = *reported_on;
    unknown_since_s_ = -1;
    on_now = *reported_on;
    known_off_ = !*reported_on;
  } else {
    // Not known: on until the lease has run out since we last knew, if it was on then.
    if (unknown_since_s_ < 0) unknown_since_s_ = now_s;
    on_now = last_known_on_ && now_s - unknown_since_s_ < lease_s_;
    known_off_ = false;
  }
  if (on_now && on_since_s_ < 0) on_since_s_ = now_s;
  if (!on_now && on_since_s_ >= 0) {
    // A lease that ran out while unknown ends exactly at its expiry, not at this tick.
    const double until =
        unknown_since_s_ >= 0 ? std::min(now_s, unknown_since_s_ + lease_s_) : now_s;
    spans_.push_back({on_since_s_, std::max(on_since_s_, until)});
    on_since_s_ = -1;
  }
}

void LaserAccount::Finish(double now_s) {
  end_s_ = std::max(end_s_, now_s);
  if (on_since_s_ >= 0) {
    spans_.push_back({on_since_s_, now_s});
    on_since_s_ = -1;
  }
}

double LaserAccount::on_total_s() const {
  double on = 0;
  for (const auto& [a, b] : spans_) on += b - a;
  if (on_since_s_ >= 0) on += end_s_ - on_since_s_;
  return on;
}

double LaserAccount::longest_on_s() const {
  double longest = on_since_s_ >= 0 ? end_s_ - on_since_s_ : 0;
  for (const auto& [a, b] : spans_) longest = std::max(longest, b - a);
  return longest;
}

double LaserAccount::duty_max() const {
  if (window_s_ <= 0) return 0;
  std::vector<std::pair<double, double>> all = spans_;
  if (on_since_s_ >= 0) all.push_back({on_since_s_, end_s_});
  // The on-time in a window is piecewise linear in its start, so its maximum is at a window
  // that starts or ends at a span's edge: try exactly those.
  std::vector<double> starts;
  for (const auto& [a, b] : all) {
    starts.push_back(a);
    starts.push_back(b - window_s_);
  }
  double best = 0;
  for (const double w0 : starts) {
    double on = 0;
    for (const auto& [a, b] : all)
      on += std::max(0.0, std::min(b, w0 + window_s_) - std::max(a, w0));
    best = std::max(best, on / window_s_);
  }
  return best;
}

}  // namespace lintel::loop
