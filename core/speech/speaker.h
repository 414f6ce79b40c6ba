// The speech channel: the queue's policy, the voice and the outputs, driven by the time it is
// given. SpeechChannel runs in the caller's thread (simulated time: the tests' ticks drive it);
// SpeechThread runs a channel on its own thread against the real clock, so rendering and the
// sound output never block the loop. Both report what was begun, finished, cut and dropped.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/speech/audio_out.h"
#include "core/speech/speech_queue.h"
#include "core/speech/voice.h"

namespace lintel::speech {

struct SpeechReport {
  enum class Kind { kBegun, kFinished, kCut, kDropped } kind = Kind::kBegun;
  Utterance u;
  std::string text;   // as said (kDropped: as it would have been said)
  double time_s = 0;  // when it happened
  // kBegun: from the decision (or, for news that waited behind another phrase, from the end of
  // that phrase) to the first sample handed to the outputs; and how long it waited.
  double latency_ms = 0, waited_ms = 0;
  double audio_s = 0;  // kBegun: the phrase's length; kCut: what was played
  std::string why;     // kCut, kDropped
};
const char* ReportKindName(SpeechReport::Kind k);  // begun, finished, cut, dropped

// What the loop's host talks to: a channel in its thread or on its own.
class Speaker {
 public:
  virtual ~Speaker() = default;
  virtual void Offer(Utterance u, double now_s) = 0;
  // A doorway that failed a later verification: its phrases are dropped (the one being said is
  // cut) and, if it was already said, "doorway no longer confirmed" is said.
  virtual void Withdraw(int doorway, double now_s) = 0;
  virtual void Tick(double now_s) = 0;  // a channel in the caller's thread plays up to now_s
  virtual std::vector<SpeechReport> TakeReports() = 0;
  virtual std::string error() const = 0;  // the first problem of the voice or an output
};

struct ChannelOptions {
  PhraseTable table = BuiltInPhrases(SpeechLanguage::kEnglish);
  VoiceSettings voice;
  double max_age_s = 3;
  bool speak_repeats = true;
  double lead_s = 0;  // samples written this far ahead of the clock (a sound card's buffer)
};
ChannelOptions ChannelOptionsFor(const NotifyParams& p, const PhraseTable& table);

class SpeechChannel : public Speaker {
 public:
  // `clock` times the first sample (the real clock on a thread; nullptr: the tick's time).
  SpeechChannel(ChannelOptions options, std::unique_ptr<Synthesizer> voice,
                std::vector<std::unique_ptr<AudioOut>> outputs,
                std::function<double()> clock = nullptr);
  void Offer(Utterance u, double now_s) override;
  void Withdraw(int doorway, double now_s) override;
  void Tick(double now_s) override;
  std::vector<SpeechReport> TakeReports() override;
  std::string error() const override;

  bool speaking() const { return current_.has_value(); }
  bool idle() const;          // nothing being said or waiting
  void CutNow(double now_s);  // the phrase being said stops (the end of a run)
  // Says `text` now, before anything else (the bench's Say button).
  void SayNow(const std::string& text, double now_s);
  const ChannelOptions& options() const { return options_; }

 private:
  struct Playing {
    Utterance u;
    std::string text;
    Audio audio;
    double start_s = 0;
    size_t written = 0;  // samples handed to the outputs
  };
  std::string TextOf(const Utterance& u, double now_s) const;
  void Begin(Utterance u, double now_s);
  void PlayTo(double now_s);
  void Cut(const std::string& why, double now_s);
  void Report(SpeechReport::Kind k, const Utterance& u, const std::string& text, double t,
              const std::string& why = "");

  ChannelOptions options_;
  std::unique_ptr<Synthesizer> voice_;
  std::vector<std::unique_ptr<AudioOut>> outputs_;
  std::function<double()> clock_;
  SpeechQueue queue_;
  std::optional<Playing> current_;
  std::optional<std::string> say_now_;
  double free_since_s_ = -1e18;     // the last phrase ended (cut or whole)
  std::vector<int> said_doorways_;  // doorways whose phrase has begun (a withdrawal is said)
  uint64_t next_id_ = 1;
  std::vector<SpeechReport> reports_;
  std::string voice_error_;
};

// A channel on its own thread: Offer and Withdraw return at once; the thread renders and
// plays against `clock` (wakes every 10 ms while a phrase plays or waits).
class SpeechThread : public Speaker {
 public:
  SpeechThread(std::unique_ptr<SpeechChannel> channel, std::function<double()> clock);
  ~SpeechThread() override;  // as Stop()
  // What is being said is cut and the thread joined (its last reports can still be taken).
  void Stop();
  void Offer(Utterance u, double now_s) override;
  void Withdraw(int doorway, double now_s) override;
  void Tick(double) override {}
  std::vector<SpeechReport> TakeReports() override;
  std::string error() const override;
  void SayNow(const std::string& text);
  void CutNow();  // the phrase being said stops; what waits stays
  // The reports so far, waiting up to timeout_s of the clock for at least one.
  std::vector<SpeechReport> WaitForReports(double timeout_s);
  // Until nothing is waiting or being said, or `timeout_s` of the clock: for the end of a run.
  bool Drain(double timeout_s);

 private:
  void Run();
  struct Inbox {
    std::optional<Utterance> offer;
    std::optional<int> withdraw;
    std::optional<std::string> say_now;
    bool cut = false;
  };
  std::unique_ptr<SpeechChannel> channel_;
  std::function<double()> clock_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::vector<Inbox> inbox_;
  std::vector<SpeechReport> outbox_;
  bool stop_ = false, idle_ = true, dead_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace lintel::speech
