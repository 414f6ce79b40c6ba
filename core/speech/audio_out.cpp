#include "core/speech/audio_out.h"

#include <alsa/asoundlib.h>

#include <cstdio>
#include <filesystem>

#include "core/util/atomic_file.h"

namespace lintel::speech {

namespace fs = std::filesystem;

void MemoryOut::Begin(uint64_t id, const std::string& text, double at_s, int sample_rate) {
  clips_.push_back({id, text, at_s, sample_rate, {}, false, false});
}
void MemoryOut::Write(std::span<const int16_t> samples) {
  if (!clips_.empty())
    clips_.back().samples.insert(clips_.back().samples.end(), samples.begin(), samples.end());
}
void MemoryOut::End(bool cut) {
  if (clips_.empty()) return;
  clips_.back().cut = cut;
  clips_.back().ended = true;
}

std::string WavBytes(std::span<const int16_t> samples, int sample_rate) {
  std::string b;
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(char((v >> (8 * i)) & 0xFF));
  };
  auto u16 = [&](uint16_t v) {
    b.push_back(char(v & 0xFF));
    b.push_back(char(v >> 8));
  };
  const auto data = uint32_t(samples.size() * 2);
  b += "RIFF";
  u32(36 + data);
  b += "WAVEfmt ";
  u32(16);
  u16(1);  // PCM
  u16(1);  // mono
  u32(uint32_t(sample_rate));
  u32(uint32_t(sample_rate) * 2);  // bytes a second
  u16(2);                          // bytes a frame
  u16(16);                         // bits a sample
  b += "data";
  u32(data);
  for (const int16_t s : samples) u16(uint16_t(s));  // little-endian, as RIFF is
  return b;
}

namespace {

class WavFolder : public AudioOut {
 public:
  WavFolder(std::string dir, double origin_s) : dir_(std::move(dir)), origin_s_(origin_s) {}
  void Begin(uint64_t, const std::string&, double at_s, int sample_rate) override {
    at_s_ = at_s;
    rate_ = sample_rate;
    samples_.clear();
  }
  void Write(std::span<const int16_t> s) override {
    samples_.insert(samples_.end(), s.begin(), s.end());
  }
  void End(bool) override {
    char name[64];
    std::snprintf(name, sizeof name, "%04d-%.2fs.wav", ++count_, at_s_ - origin_s_);
    std::string e;
    if (!WriteFileAtomically((fs::path(dir_) / name).string(), WavBytes(samples_, rate_), &e) &&
        error_.empty())
      error_ = e;
  }
  std::string error() const override { return error_; }

 private:
  std::string dir_, error_;
  double origin_s_, at_s_ = 0;
  int rate_ = 22050, count_ = 0;
  std::vector<int16_t> samples_;
};

class Alsa : public AudioOut {
 public:
  Alsa(snd_pcm_t* pcm, std::string device) : pcm_(pcm), device_(std::move(device)) {}
  ~Alsa() override {
    snd_pcm_drain(pcm_);
    snd_pcm_close(pcm_);
  }
  void Begin(uint64_t, const std::string&, double, int sample_rate) override {
    if (sample_rate == rate_) return;
    // Mono 16-bit at the voice's rate, with 100 ms of buffer: a cut is heard within that.
    const int e = snd_pcm_set_params(pcm_, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1,
                                     unsigned(sample_rate), 1, 100000);
    if (e < 0) Fail("cannot play at " + std::to_string(sample_rate) + " Hz", e);
    rate_ = sample_rate;
  }
  void Write(std::span<const int16_t> s) override {
    while (!s.empty() && error_.empty()) {
      snd_pcm_sframes_t n = snd_pcm_writei(pcm_, s.data(), s.size());
      if (n < 0) n = snd_pcm_recover(pcm_, int(n), 1);  // an underrun between phrases
      if (n < 0) return Fail("write failed", int(n));
      s = s.subspan(size_t(n));
    }
  }
  void End(bool cut) override {
    if (!cut) return;  // it plays out while the next phrase is made
    snd_pcm_drop(pcm_);
    snd_pcm_prepare(pcm_);
  }
  std::string error() const override { return error_; }

 private:
  void Fail(const std::string& what, int code) {
    if (error_.empty())
      error_ = "sound output " + device_ + ": " + what + ": " + snd_strerror(code);
  }
  snd_pcm_t* pcm_;
  std::string device_, error_;
  int rate_ = 0;
};

}  // namespace

std::unique_ptr<AudioOut> OpenWavFolder(const std::string& dir, double origin_s,
                                        std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    *error = "--speech-wav " + dir + ": not a folder that can be made (" + ec.message() + ")";
    return nullptr;
  }
  return std::make_unique<WavFolder>(dir, origin_s);
}

namespace {
// alsa-lib prints its own lines to stderr ("ALSA lib confmisc.c:767: cannot find card '0'");
// the error returned says it once, in our words.
void QuietAlsa(const char*, int, const char*, int, const char*, ...) {}
}  // namespace

std::unique_ptr<AudioOut> OpenSoundOutput(const std::string& device, std::string* error) {
  snd_lib_error_set_handler(QuietAlsa);
  snd_pcm_t* pcm = nullptr;
  const int e = snd_pcm_open(&pcm, device.c_str(), SND_PCM_STREAM_PLAYBACK, 0);
  if (e < 0) {
    *error = "no sound output '" + device + "': " + snd_strerror(e);
    return nullptr;
  }
  return std::make_unique<Alsa>(pcm, device);
}

}  // namespace lintel::speech
