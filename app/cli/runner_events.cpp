#include "app/cli/runner_events.h"

namespace lintel {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

const char* RunnerEvent::Kind() const {
  return std::visit(Overloaded{[](const PacketLogged&) { return "packet"; },
                               [](const FaultInjected&) { return "injected"; },
                               [](const LinkReconnected&) { return "reconnected"; },
                               [](const RunnerFault&) { return "fault"; },
                               [](const GloveTold&) { return "glove"; },
                               [](const SessionSummary&) { return "summary"; }},
                    what);
}

nlohmann::json RunnerEvent::ToJson() const {
  nlohmann::json j = {{"t", t}, {"event", Kind()}};
  std::visit(Overloaded{[&](const PacketLogged& p) {
                          j["link"] = p.link;
                          j["dir"] = p.sent ? "sent" : "received";
                          j["text"] = p.text;
                          if (p.problem)
                            j["problem"] = true;
                          else
                            j["bytes"] = p.bytes;
                        },
                        [&](const FaultInjected& f) {
                          j["fault"] = sim::ToString(f.kind);
                          j["duration_s"] = f.duration_s;
                        },
                        [&](const LinkReconnected& r) { j["link"] = r.link; },
                        [&](const RunnerFault& f) { j["what"] = f.what; },
                        [&](const GloveTold& g) {
                          j["doorway"] = g.doorway;
                          j["latency_ms"] = g.latency_ms;
                          j["centred"] = g.centred;
                          j["glove_wait_ms"] = g.glove_wait_ms;
                        },
                        [&](const SessionSummary& s) { j["summary"] = s.summary; }},
             what);
  return j;
}

}  // namespace lintel
