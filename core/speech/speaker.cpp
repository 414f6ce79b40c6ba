#include "core/speech/speaker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/util/guarded.h"

namespace lintel::speech {

const char* ReportKindName(SpeechReport::Kind k) {
  switch (k) {
    case SpeechReport::Kind::kBegun:
      return "begun";
    case SpeechReport::Kind::kFinished:
      return "finished";
    case SpeechReport::Kind::kCut:
      return "cut";
    case SpeechReport::Kind::kDropped:
      return "dropped";
  }
  return "";
}

ChannelOptions ChannelOptionsFor(const NotifyParams& p, const PhraseTable& table) {
  ChannelOptions o;
  o.table = table;
  o.voice = VoiceFor(table, p);
  o.max_age_s = p.max_age_s;
  o.speak_repeats = p.speak_repeats;
  return o;
}

SpeechChannel::SpeechChannel(ChannelOptions options, std::unique_ptr<Synthesizer> voice,
                             std::vector<std::unique_ptr<AudioOut>> outputs,
                             std::function<double()> clock)
    : options_(std::move(options)),
      voice_(std::move(voice)),
      outputs_(std::move(outputs)),
      clock_(std::move(clock)),
      queue_(options_.max_age_s) {}

void SpeechChannel::Report(SpeechReport::Kind k, const Utterance& u, const std::string& text,
                           double t, const std::string& why) {
  SpeechReport r;
  r.kind = k;
  r.u = u;
  r.text = text;
  r.time_s = t;
  r.why = why;
  reports_.push_back(std::move(r));
}

std::string SpeechChannel::TextOf(const Utterance& u, double now_s) const {
  if (u.priority == Priority::kSafety) return SafetyPhrase(options_.table, u.safety);
  return DoorwayPhrase(options_.table, u.NewsAt(now_s));
}

void SpeechChannel::Offer(Utterance u, double now_s) {
  PlayTo(now_s);
  u.id = next_id_++;
  if (u.doorway && !options_.speak_repeats &&
      std::count(said_doorways_.begin(), said_doorways_.end(), *u.doorway)) {
    Report(SpeechReport::Kind::kDropped, u, TextOf(u, now_s), now_s,
           "said before (notify.speak_repeats is off)");
    return;
  }
  std::vector<Dropped> dropped;
  const std::optional<Utterance> speaking =
      current_ ? std::optional<Utterance>(current_->u) : std::nullopt;
  const std::optional<DropWhy> cut = queue_.Offer(u, speaking, &dropped);
  for (const Dropped& d : dropped)
    Report(SpeechReport::Kind::kDropped, d.u, TextOf(d.u, now_s), now_s, DropWhyText(d.why));
  if (!cut) return;
  const Utterance was = current_->u;
  Cut(DropWhyText(*cut), now_s);
  // Cut short by a safety message, a doorway's news is said again after it, if still fresh.
  if (*cut == DropWhy::kCutBySafety) queue_.Requeue(was);
}

void SpeechChannel::Withdraw(int doorway, double now_s) {
  PlayTo(now_s);
  std::vector<Dropped> dropped;
  const std::optional<Utterance> speaking =
      current_ ? std::optional<Utterance>(current_->u) : std::nullopt;
  const bool cut = queue_.Withdraw(doorway, speaking, &dropped);
  for (const Dropped& d : dropped)
    Report(SpeechReport::Kind::kDropped, d.u, TextOf(d.u, now_s), now_s, DropWhyText(d.why));
  if (cut) Cut(DropWhyText(DropWhy::kWithdrawn), now_s);
  const auto said = std::find(said_doorways_.begin(), said_doorways_.end(), doorway);
  if (said == said_doorways_.end()) return;  // never said: nothing to take back
  said_doorways_.erase(said);
  Utterance u;
  u.priority = Priority::kSafety;
  u.safety = SafetyMessage::kNoLongerConfirmed;
  u.decided_s = now_s;
  Offer(u, now_s);
}

void SpeechChannel::SayNow(const std::string& text, double now_s) {
  PlayTo(now_s);
  if (current_) Cut("the Say button", now_s);
  say_now_ = text;
}

void SpeechChannel::Begin(Utterance u, double now_s) {
  Playing p;
  p.u = u;
  p.text = say_now_ ? *say_now_ : TextOf(u, now_s);
  say_now_.reset();
  std::string e;
  if (!voice_->Render(p.text, options_.voice, &p.audio, &e)) {
    if (voice_error_.empty()) voice_error_ = e;
    Report(SpeechReport::Kind::kDropped, u, p.text, now_s, e);
    return;
  }
  p.start_s = now_s;
  for (auto& out : outputs_) out->Begin(u.id, p.text, now_s, p.audio.sample_rate);
  if (u.doorway &&
      std::find(said_doorways_.begin(), said_doorways_.end(), *u.doorway) == said_doorways_.end())
    said_doorways_.push_back(*u.doorway);
  current_ = std::move(p);
  PlayTo(now_s);
  // The first sample goes out now (simulated time: at the tick; on a thread: when the outputs
  // have taken the first buffer).
  const double first = clock_ ? clock_() : now_s;
  Report(SpeechReport::Kind::kBegun, u, current_ ? current_->text : "", now_s);
  const double from = std::max(u.decided_s, free_since_s_);
  reports_.back().latency_ms = 1000 * (first - from);
  reports_.back().waited_ms = 1000 * std::max(0.0, from - u.decided_s);
  reports_.back().audio_s = current_ ? current_->audio.seconds() : 0;
}

void SpeechChannel::PlayTo(double now_s) {
  if (!current_) return;
  Playing& p = *current_;
  const auto& s = p.audio.samples;
  const double ahead = std::max(0.0, now_s - p.start_s + options_.lead_s);
  const size_t due = std::min(s.size(), size_t(std::floor(ahead * p.audio.sample_rate)));
  if (due > p.written) {
    for (auto& out : outputs_)
      out->Write(std::span<const int16_t>(s.data() + p.written, due - p.written));
    p.written = due;
  }
  if (p.written == s.size() && now_s >= p.start_s + p.audio.seconds()) {
    for (auto& out : outputs_) out->End(false);
    Report(SpeechReport::Kind::kFinished, p.u, p.text, now_s);
    reports_.back().audio_s = p.audio.seconds();
    current_.reset();
    free_since_s_ = now_s;
  }
}

void SpeechChannel::Cut(const std::string& why, double now_s) {
  if (!current_) return;
  for (auto& out : outputs_) out->End(true);
  Report(SpeechReport::Kind::kCut, current_->u, current_->text, now_s, why);
  reports_.back().audio_s = std::min(current_->audio.seconds(), now_s - current_->start_s);
  current_.reset();
  free_since_s_ = now_s;
}

void SpeechChannel::Tick(double now_s) {
  PlayTo(now_s);
  if (say_now_ && !current_) {
    Utterance u;
    u.priority = Priority::kSafety;  // nothing goes before it
    u.id = next_id_++;
    u.decided_s = now_s;
    Begin(u, now_s);
  }
  while (!current_) {
    std::vector<Dropped> dropped;
    std::optional<Utterance> next = queue_.Next(now_s, &dropped);
    for (const Dropped& d : dropped)
      Report(SpeechReport::Kind::kDropped, d.u, TextOf(d.u, now_s), now_s, DropWhyText(d.why));
    if (!next) break;
    Begin(*next, now_s);
  }
}

std::vector<SpeechReport> SpeechChannel::TakeReports() {
  std::vector<SpeechReport> r;
  r.swap(reports_);
  return r;
}

std::string SpeechChannel::error() const {
  if (!voice_error_.empty()) return voice_error_;
  for (const auto& out : outputs_)
    if (!out->error().empty()) return out->error();
  return "";
}

void SpeechChannel::CutNow(double now_s) { Cut("the run ended", now_s); }

bool SpeechChannel::idle() const { return !current_ && queue_.empty() && !say_now_; }

SpeechThread::SpeechThread(std::unique_ptr<SpeechChannel> channel, std::function<double()> clock)
    : channel_(std::move(channel)), clock_(std::move(clock)) {
  thread_ = GuardedThread(
      "speech", [this] { Run(); },
      [this](const std::string& e) {
        std::lock_guard<std::mutex> lock(mu_);
        error_ = e;
        idle_ = true;
        dead_ = true;  // what comes later is not taken: nobody would say it
        cv_.notify_all();
      });
}

SpeechThread::~SpeechThread() { Stop(); }

void SpeechThread::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SpeechThread::Run() {
  for (;;) {
    std::vector<Inbox> in;
    {
      std::unique_lock<std::mutex> lock(mu_);
      const auto woken = [&] { return stop_ || !inbox_.empty(); };
      // Idle: asleep until something comes; speaking: every 10 ms, to keep the output fed.
      if (idle_)
        cv_.wait(lock, woken);
      else
        cv_.wait_for(lock, std::chrono::milliseconds(10), woken);
      if (stop_) break;
      in.swap(inbox_);
    }
    FaultPoint("speech");
    const double now = clock_();
    for (Inbox& x : in) {
      if (x.offer) channel_->Offer(*x.offer, now);
      if (x.withdraw) channel_->Withdraw(*x.withdraw, now);
      if (x.say_now) channel_->SayNow(*x.say_now, now);
      if (x.cut) channel_->CutNow(now);
    }
    channel_->Tick(now);
    std::vector<SpeechReport> r = channel_->TakeReports();
    std::lock_guard<std::mutex> lock(mu_);
    outbox_.insert(outbox_.end(), r.begin(), r.end());
    idle_ = channel_->idle() && inbox_.empty();
    if (error_.empty()) error_ = channel_->error();
    cv_.notify_all();
  }
  channel_->CutNow(clock_());
  std::vector<SpeechReport> r = channel_->TakeReports();
  std::lock_guard<std::mutex> lock(mu_);
  outbox_.insert(outbox_.end(), r.begin(), r.end());
  idle_ = true;
}

void SpeechThread::Offer(Utterance u, double) {
  std::lock_guard<std::mutex> lock(mu_);
  if (dead_) return;
  inbox_.push_back({u, std::nullopt, std::nullopt, false});
  idle_ = false;
  cv_.notify_all();
}

void SpeechThread::Withdraw(int doorway, double) {
  std::lock_guard<std::mutex> lock(mu_);
  if (dead_) return;
  inbox_.push_back({std::nullopt, doorway, std::nullopt, false});
  idle_ = false;
  cv_.notify_all();
}

void SpeechThread::SayNow(const std::string& text) {
  std::lock_guard<std::mutex> lock(mu_);
  if (dead_) return;
  inbox_.push_back({std::nullopt, std::nullopt, text, false});
  idle_ = false;
  cv_.notify_all();
}

void SpeechThread::CutNow() {
  std::lock_guard<std::mutex> lock(mu_);
  if (dead_) return;
  inbox_.push_back({std::nullopt, std::nullopt, std::nullopt, true});
  idle_ = false;
  cv_.notify_all();
}

std::vector<SpeechReport> SpeechThread::WaitForReports(double timeout_s) {
  const double until = clock_() + timeout_s;
  std::unique_lock<std::mutex> lock(mu_);
  while (outbox_.empty() && clock_() < until) cv_.wait_for(lock, std::chrono::milliseconds(20));
  std::vector<SpeechReport> r;
  r.swap(outbox_);
  return r;
}

std::vector<SpeechReport> SpeechThread::TakeReports() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<SpeechReport> r;
  r.swap(outbox_);
  return r;
}

std::string SpeechThread::error() const {
  std::lock_guard<std::mutex> lock(mu_);
  return error_;
}

bool SpeechThread::Drain(double timeout_s) {
  const double until = clock_() + timeout_s;
  std::unique_lock<std::mutex> lock(mu_);
  while (!(idle_ && inbox_.empty())) {
    if (clock_() >= until) return false;
    cv_.wait_for(lock, std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace lintel::speech
