#include "core/loop/session_tally.h"

#include <algorithm>
#include <cmath>

namespace lintel::loop {

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double last = double(values.size() - 1);
  return values[size_t(std::clamp(std::round(q * last), 0.0, last))];
}

LatencyStats LatencyStats::Of(const std::vector<double>& values) {
  return {Percentile(values, 0.5), Percentile(values, 0.95), Percentile(values, 1.0),
          values.size()};
}

nlohmann::json LatencyStats::ToJson() const {
  return {{"median", median}, {"p95", p95}, {"max", max}, {"n", n}};
}

void SessionTally::OnEvent(const LoopEvent& e) {
  if (const auto* v = e.As<VerifyEvent>()) {
    ++verifications;
    verified += v->verified;
  }
  if (const auto* f = e.As<FaultEvent>()) OnFault(FaultKindName(f->kind));
}

void SessionTally::OnFault(const std::string& kind) {
  ++faults;
  ++fault_kinds[kind];
}

void SessionTally::OnAnnounced(const Announcement& a, double latency_ms) {
  ++announcements;
  (a.centred ? centred_ms : latencies_ms).push_back(latency_ms);
  if (a.waited_s > 0) glove_wait_ms.push_back(1000 * a.waited_s);
}

}  // namespace lintel::loop
