// Where spoken samples go: the machine's sound output (ALSA, which PulseAudio and PipeWire
// serve too), a folder of WAV files (--speech-wav DIR: one per phrase, to listen to a run
// later), or memory (tests). A phrase is Begin, Write as it plays, End (cut or whole).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lintel::speech {

class AudioOut {
 public:
  virtual ~AudioOut() = default;
  virtual void Begin(uint64_t id, const std::string& text, double at_s, int sample_rate) = 0;
  virtual void Write(std::span<const int16_t> samples) = 0;
  // cut: the phrase was stopped early (the sound output drops what it still holds).
  virtual void End(bool cut) = 0;
  // The first problem (a device that failed, a file not written); "" while all is well.
  virtual std::string error() const = 0;
};

// What was played, phrase by phrase (tests; the bench's Say button).
struct Clip {
  uint64_t id = 0;
  std::string text;
  double at_s = 0;
  int sample_rate = 0;
  std::vector<int16_t> samples;
  bool cut = false, ended = false;
  double seconds() const { return sample_rate ? double(samples.size()) / sample_rate : 0; }
};
class MemoryOut : public AudioOut {
 public:
  void Begin(uint64_t id, const std::string& text, double at_s, int sample_rate) override;
  void Write(std::span<const int16_t> samples) override;
  void End(bool cut) override;
  std::string error() const override { return ""; }
  const std::vector<Clip>& clips() const { return clips_; }

 private:
  std::vector<Clip> clips_;
};

// DIR/0001-12.34s.wav, ...: each phrase as it was played (a cut one is cut), 16-bit mono,
// written atomically when the phrase ends, named by its time since origin_s (the run's start).
// The folder is made if missing.
std::unique_ptr<AudioOut> OpenWavFolder(const std::string& dir, double origin_s,
                                        std::string* error);
// The RIFF/WAVE bytes of 16-bit mono samples.
std::string WavBytes(std::span<const int16_t> samples, int sample_rate);

// An ALSA PCM ("default", or "null" to play into nothing): nullptr with *error when there is
// no such output (no sound card, no server).
std::unique_ptr<AudioOut> OpenSoundOutput(const std::string& device, std::string* error);

}  // namespace lintel::speech
