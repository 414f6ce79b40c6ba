// What the loop runner writes to its log besides the loop's own events (core/loop/
// loop_events.h) and the speech reports: every kind a type, its JSON beside it, so a reader of
// the log and the code that writes it agree on one list.
//
//   {"t": 2.04, "event": "packet", "link": "controller", "dir": "sent", "text": "Laser 1",
//    "bytes": "81 05 00 01"}                      (a line that did not parse: "problem": true)
//   {"t": 4.0, "event": "injected", "fault": "unplug", "duration_s": 1.5}
//   {"t": 5.6, "event": "reconnected", "link": "controller"}
//   {"t": 7.1, "event": "fault", "what": "glove: write failed"}
//   {"t": 9.3, "event": "glove", "doorway": 2, "latency_ms": 61, "centred": false,
//    "glove_wait_ms": 0}
//   {"t": 30.0, "event": "summary", "summary": {...}}
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "core/sim/sim_fault.h"

namespace lintel {

struct PacketLogged {  // a packet sent to or received from a device
  std::string link;    // "controller" or "glove"
  bool sent = false;
  std::string text;      // as the protocol describes it
  bool problem = false;  // bytes that did not make a packet
  std::string bytes;     // "81 05 00 01" (none for a problem)
};
struct FaultInjected {  // a scheduled fault of the simulated devices began
  sim::SimFaultKind kind = sim::SimFaultKind::kUnplug;
  double duration_s = 0;
};
struct LinkReconnected {
  std::string link;
};
struct RunnerFault {  // a fault outside the loop's own: the glove's write, the speech output
  std::string what;
};
struct GloveTold {  // the glove was told of a verified doorway
  int doorway = 0;
  double latency_ms = 0;  // from the frame the verification was decided on
  bool centred = false;
  double glove_wait_ms = 0;  // waiting for the glove's previous pattern
};
struct SessionSummary {
  nlohmann::json summary;
};

struct RunnerEvent {
  using What = std::variant<PacketLogged, FaultInjected, LinkReconnected, RunnerFault, GloveTold,
                            SessionSummary>;
  double t = 0;  // seconds since the session's start
  What what;
  const char* Kind() const;  // "packet", "injected", ...
  nlohmann::json ToJson() const;
};

}  // namespace lintel
