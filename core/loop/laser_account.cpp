// Laser on-time from the controller's reports, with the lease bounding what is not known.
#include "core/loop/laser_account.h"

#include <algorithm>

#include "core/loop/duty_window.h"

namespace lintel::loop {

LaserAccount::LaserAccount(double start_s, double lease_s, double window_s)
    : lease_s_(lease_s), window_s_(window_s), end_s_(start_s) {}

LaserAccount::Evidence LaserAccount::EvidenceOf(const devices::Controller& c) {
  return {c.link_ok(), c.link_ok() ? c.state().laser : std::nullopt, c.state().laser_reported_s,
          c.last_renewal_s()};
}

void LaserAccount::Observe(double now_s, const Evidence& e) {
  end_s_ = std::max(end_s_, now_s);
  // The lease's bound on what was known before this observation: a laser last seen on was
  // off by then at the latest.
  const double bound = std::max(reported_s_, e.renewed_s) + lease_s_;
  const bool fresh = e.link_ok && e.reported_on && e.reported_s > reported_s_;
  if (fresh) {
    last_known_on_ = *e.reported_on;
    reported_s_ = e.reported_s;
  }
  known_off_ = e.link_ok && e.reported_on == std::optional<bool>(false);
  const bool on_now = last_known_on_ && now_s < std::max(reported_s_, e.renewed_s) + lease_s_;
  if (on_now && on_since_s_ < 0) on_since_s_ = fresh ? e.reported_s : now_s;
  if (!on_now && on_since_s_ >= 0) {
    // Off by the report that says so, and by the lease's expiry at the latest: a gap in the
    // evidence (the reports stopped, the host itself was stopped) counts no longer than that.
    const double off = fresh ? std::min(now_s, e.reported_s) : now_s;
    spans_.push_back({on_since_s_, std::max(on_since_s_, std::min(off, bound))});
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
  std::vector<std::pair<double, double>> all = spans_;
  if (on_since_s_ >= 0) all.push_back({on_since_s_, end_s_});
  return MaxDuty(all, window_s_);
}

}  // namespace lintel::loop
