// The counts and latencies a loop session reports (the runner's summary), kept from the loop's
// typed events and the glove's announcements: pure arithmetic, no I/O, no clock.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/loop/doorway_loop.h"

namespace lintel::loop {

// The value at rank round(q (n - 1)) of the sorted values (q in [0, 1]); 0 for none.
double Percentile(std::vector<double> values, double q);

struct LatencyStats {
  double median = 0, p95 = 0, max = 0;
  size_t n = 0;
  static LatencyStats Of(const std::vector<double>& values);
  nlohmann::json ToJson() const;
};

class SessionTally {
 public:
  void OnFrame() { ++frames; }
  void OnEvent(const LoopEvent& e);       // verifications, faults by kind
  void OnFault(const std::string& kind);  // a fault the loop did not raise (the runner's)
  // A pattern the glove accepted: its latency from the trigger frame, less the glove wait (ms).
  void OnAnnounced(const Announcement& a, double latency_ms);

  int frames = 0, verifications = 0, verified = 0, announcements = 0, faults = 0;
  std::map<std::string, int> fault_kinds;
  std::vector<double> latencies_ms, centred_ms, glove_wait_ms;
};

}  // namespace lintel::loop
