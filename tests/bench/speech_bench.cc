// Speech's latency from the loop's decision to the first sample handed to the sound output:
// the built-in corridor's announcements, as the loop made them (in simulated time), each
// offered to a speech thread in real time as the runner does, with ALSA's null device as the
// sound output (a machine without a sound card has no other) and memory beside it. Each
// iteration is one announcement; the phrase is cut once begun, so the next starts idle.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "core/rig/frame_grabber.h"
#include "core/speech/speaker.h"
#include "tests/support/sim_time_rig.h"

namespace {

using namespace lintel;

std::vector<speech::Utterance> CorridorAnnouncements() {
  DetectorParams p;
  p.notify.speech = true;
  testing::SimTimeRig rig("corridor", p);
  rig.Run(60);
  std::vector<speech::Utterance> out;
  for (const loop::GloveNews& n : rig.told()) {
    speech::Utterance u;
    u.doorway = n.announcement.doorway;
    u.news = {n.announcement.distance_m, n.announcement.bearing_deg, n.announcement.width_m};
    u.chair_speed = p.loop.chair_speed;
    out.push_back(u);
  }
  return out;
}

void BM_SpeechDecisionToFirstSample(benchmark::State& state) {
  static const std::vector<speech::Utterance> news = CorridorAnnouncements();
  std::string e;
  std::vector<std::unique_ptr<speech::AudioOut>> outs;
  if (auto null = speech::OpenSoundOutput("null", &e)) outs.push_back(std::move(null));
  outs.push_back(std::make_unique<speech::MemoryOut>());
  speech::ChannelOptions o;
  o.lead_s = 0.1;  // as the runner keeps a sound card's buffer
  speech::SpeechThread thread(std::make_unique<speech::SpeechChannel>(
                                  o, speech::OpenEspeak(&e), std::move(outs), loop::MonotonicS),
                              loop::MonotonicS);
  std::vector<double> ms;
  size_t i = 0;
  for (auto _ : state) {
    speech::Utterance u = news[i++ % news.size()];
    u.decided_s = loop::MonotonicS();
    thread.Offer(u, u.decided_s);
    double latency = -1;
    while (latency < 0)
      for (const speech::SpeechReport& r : thread.WaitForReports(5))
        if (r.kind == speech::SpeechReport::Kind::kBegun) latency = r.latency_ms;
    thread.CutNow();
    thread.Drain(5);
    thread.TakeReports();
    state.SetIterationTime(latency / 1000);
    ms.push_back(latency);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p95_ms"] = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
  state.counters["phrases"] = double(news.size());
}
BENCHMARK(BM_SpeechDecisionToFirstSample)
    ->UseManualTime()
    ->Iterations(60)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
