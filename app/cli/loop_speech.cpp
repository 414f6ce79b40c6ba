#include "app/cli/loop_speech.h"

#include <cstdio>
#include <iostream>

#include "core/loop/session_tally.h"
#include "core/rig/frame_grabber.h"

namespace lintel {

std::unique_ptr<speech::SpeechThread> StartSpeech(const LoopArgs& o, const NotifyParams& p,
                                                  double t0, std::string* error) {
  speech::PhraseTable table = speech::BuiltInPhrases(p.language);
  if (!o.speech_phrases.empty()) {
    auto loaded = speech::LoadPhraseTable(o.speech_phrases, error);
    if (!loaded) return nullptr;
    table = *loaded;
  }
  std::unique_ptr<speech::Synthesizer> voice = speech::OpenEspeak(error);
  if (!voice) return nullptr;
  speech::ChannelOptions options = speech::ChannelOptionsFor(p, table);
  // Said once now, so a voice that does not exist stops the run before it starts.
  speech::Audio probe;
  if (!voice->Render(table.At("kind"), options.voice, &probe, error)) return nullptr;
  std::vector<std::unique_ptr<speech::AudioOut>> outputs;
  if (o.speech_device != "none") {
    std::string why;
    if (auto out = speech::OpenSoundOutput(o.speech_device, &why)) {
      outputs.push_back(std::move(out));
      options.lead_s = 0.1;  // the sound output's buffer is kept this far ahead
    } else {
      std::cerr << "lintel: speech: " << why
                << "; phrases go to the log, the recording and --speech-wav only\n";
    }
  }
  if (!o.speech_wav.empty()) {
    auto wav = speech::OpenWavFolder(o.speech_wav, t0, error);
    if (!wav) return nullptr;
    outputs.push_back(std::move(wav));
  }
  auto channel = std::make_unique<speech::SpeechChannel>(options, std::move(voice),
                                                         std::move(outputs), loop::MonotonicS);
  return std::make_unique<speech::SpeechThread>(std::move(channel), loop::MonotonicS);
}

void SpeechTally::Note(const speech::SpeechReport& r) {
  switch (r.kind) {
    case speech::SpeechReport::Kind::kBegun:
      ++begun;
      latency_ms.push_back(r.latency_ms);
      if (r.waited_ms > 0) waited_ms.push_back(r.waited_ms);
      break;
    case speech::SpeechReport::Kind::kCut:
      ++cut;
      break;
    case speech::SpeechReport::Kind::kDropped:
      ++dropped;
      break;
    case speech::SpeechReport::Kind::kFinished:
      break;
  }
}

nlohmann::json SpeechTally::ToJson() const {
  return {{"phrases", begun},
          {"cut", cut},
          {"dropped", dropped},
          {"latency_ms", loop::LatencyStats::Of(latency_ms).ToJson()},
          {"waited_ms", loop::LatencyStats::Of(waited_ms).ToJson()}};
}

std::string SpeechTally::Line() const {
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "speech: %d phrases (%d cut, %d dropped unsaid); from the decision to the first "
                "sample: median %.1f ms, p95 %.1f ms",
                begun, cut, dropped, loop::Percentile(latency_ms, 0.5),
                loop::Percentile(latency_ms, 0.95));
  std::string line = buf;
  if (!waited_ms.empty()) {
    std::snprintf(buf, sizeof buf, "; %zu waited for the phrase before (median %.0f ms)",
                  waited_ms.size(), loop::Percentile(waited_ms, 0.5));
    line += buf;
  }
  return line;
}

nlohmann::json SpeechJson(const speech::SpeechReport& r, double t0) {
  nlohmann::json j = {
      {"t", r.time_s - t0},
      {"event", "speech"},
      {"what", speech::ReportKindName(r.kind)},
      {"text", r.text},
      {"priority", r.u.priority == speech::Priority::kSafety ? "safety" : "doorway"}};
  if (r.u.doorway) j["doorway"] = *r.u.doorway;
  if (!r.why.empty()) j["why"] = r.why;
  if (r.kind == speech::SpeechReport::Kind::kBegun) {
    j["latency_ms"] = r.latency_ms;
    j["waited_ms"] = r.waited_ms;
    j["audio_s"] = r.audio_s;
  }
  if (r.kind == speech::SpeechReport::Kind::kCut) j["played_s"] = r.audio_s;
  return j;
}

}  // namespace lintel
