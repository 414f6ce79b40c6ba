// Text to samples with espeak-ng (Debian's libespeak-ng), synchronously into memory: the
// channel decides when and where the samples go (the sound output, a WAV file, a test).
// espeak-ng keeps one global state per process; every render holds one lock.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/params/params.h"
#include "core/speech/phrases.h"

namespace lintel::speech {

struct VoiceSettings {
  std::string name = "en";  // espeak-ng voice, with a variant: "en+f3"
  int rate_wpm = 175, volume = 100, pitch = 50;
};
// The voice for the table's language and the chosen variant.
VoiceSettings VoiceFor(const PhraseTable& t, const NotifyParams& p);

struct Audio {
  std::vector<int16_t> samples;  // mono
  int sample_rate = 22050;       // Hz
  double seconds() const { return sample_rate ? double(samples.size()) / sample_rate : 0; }
};

class Synthesizer {
 public:
  virtual ~Synthesizer() = default;
  // False with *error (no voice of that name, espeak-ng failed).
  virtual bool Render(const std::string& text, const VoiceSettings& v, Audio* out,
                      std::string* error) = 0;
};

// espeak-ng, set up once per process; nullptr with *error when its data is missing.
std::unique_ptr<Synthesizer> OpenEspeak(std::string* error);

}  // namespace lintel::speech
