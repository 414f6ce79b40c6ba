#include "core/speech/voice.h"

#include <espeak-ng/speak_lib.h>

#include <cstring>
#include <mutex>

namespace lintel::speech {

namespace {

std::mutex& EspeakMutex() {
  static std::mutex m;
  return m;
}

// The Audio being filled: one render at a time, under EspeakMutex (a buffer without events
// carries no user data, so the target cannot ride on the events).
Audio* g_target = nullptr;

int OnSamples(short* wav, int n, espeak_EVENT*) {
  if (g_target && wav && n > 0) g_target->samples.insert(g_target->samples.end(), wav, wav + n);
  return 0;  // go on
}

class Espeak : public Synthesizer {
 public:
  explicit Espeak(int rate) : sample_rate_(rate) {}
  bool Render(const std::string& text, const VoiceSettings& v, Audio* out,
              std::string* error) override {
    std::lock_guard<std::mutex> lock(EspeakMutex());
    if (espeak_SetVoiceByName(v.name.c_str()) != EE_OK) {
      *error = "espeak-ng has no voice '" + v.name + "'";
      return false;
    }
    espeak_SetParameter(espeakRATE, v.rate_wpm, 0);
    espeak_SetParameter(espeakVOLUME, v.volume, 0);
    espeak_SetParameter(espeakPITCH, v.pitch, 0);
    out->samples.clear();
    out->sample_rate = sample_rate_;
    g_target = out;
    const espeak_ERROR e = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                        espeakCHARS_UTF8, nullptr, nullptr);
    g_target = nullptr;
    if (e != EE_OK) {
      *error = "espeak-ng could not say '" + text + "'";
      return false;
    }
    return true;
  }

 private:
  int sample_rate_;
};

}  // namespace

VoiceSettings VoiceFor(const PhraseTable& t, const NotifyParams& p) {
  VoiceSettings v;
  v.name = t.voice;
  switch (p.voice) {
    case SpeechVoice::kDefault:
      break;
    case SpeechVoice::kFemale:
      v.name += "+f3";
      break;
    case SpeechVoice::kMale:
      v.name += "+m3";
      break;
    case SpeechVoice::kWhisper:
      v.name += "+whisper";
      break;
  }
  v.rate_wpm = p.rate_wpm;
  v.volume = p.volume;
  v.pitch = p.pitch;
  return v;
}

std::unique_ptr<Synthesizer> OpenEspeak(std::string* error) {
  std::lock_guard<std::mutex> lock(EspeakMutex());
  static int rate = 0;  // espeak-ng's sample rate, once it is set up
  if (rate <= 0) {
    // Synchronous: espeak_Synth returns when the text is rendered, through OnSamples; 100 ms
    // buffers.
    rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 100, nullptr, espeakINITIALIZE_DONT_EXIT);
    if (rate <= 0) {
      *error = "espeak-ng did not start (is espeak-ng-data installed?)";
      return nullptr;
    }
    espeak_SetSynthCallback(OnSamples);
  }
  return std::make_unique<Espeak>(rate);
}

}  // namespace lintel::speech
