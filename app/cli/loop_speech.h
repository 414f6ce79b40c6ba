// Speech in `lintel --no-gui loop --speech`: the channel on its own thread with the sound
// output (and --speech-wav), and the session's account of what it said.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "core/speech/speaker.h"

namespace lintel {

// The voice, the phrase table (--speech-phrases) and the outputs: the ALSA device unless
// --speech-device none, and --speech-wav DIR. A missing sound output is said on stderr and
// the run goes on (the log, the recording and --speech-wav still get every phrase); a voice
// or phrase table that does not work is an error: nullptr with *error.
// WAV files are named by their time since t0 (the run's start).
std::unique_ptr<speech::SpeechThread> StartSpeech(const LoopArgs& o, const NotifyParams& p,
                                                  double t0, std::string* error);

// What was said, cut and dropped, and the decision-to-first-sample latency (ms).
struct SpeechTally {
  int begun = 0, cut = 0, dropped = 0;
  std::vector<double> latency_ms, waited_ms;
  void Note(const speech::SpeechReport& r);
  nlohmann::json ToJson() const;
  std::string Line() const;  // "speech: 12 phrases (3 cut, 1 dropped); ..."
};

// The log line of a report (the README's log format: event "speech").
nlohmann::json SpeechJson(const speech::SpeechReport& r, double t0);

}  // namespace lintel
