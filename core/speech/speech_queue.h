// Which phrase is said next, and which is never said: the policy of the speech channel, pure
// (no audio, no clock of its own), so a test drives it in simulated time.
//
//   - Safety messages come first: one cuts a doorway phrase being spoken (which is said again
//     afterwards if it is still fresh) and goes before every doorway phrase waiting; the same
//     safety message is not queued twice.
//   - Newer news of a doorway replaces its older phrase: the waiting one is dropped, the one
//     being spoken is cut.
//   - News of other doorways waits its turn, nearest first, as the glove does.
//   - A doorway phrase is dropped, not spoken late, when its doorway is withdrawn (a later
//     verification failed), passed, or the news is older than notify.max_age_s.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "core/speech/utterance.h"

namespace lintel::speech {

enum class DropWhy { kSuperseded, kWithdrawn, kPassed, kTooOld, kCutBySafety };
const char* DropWhyText(DropWhy why);  // "newer news of the doorway", "withdrawn", ...

struct Dropped {
  Utterance u;
  DropWhy why;
};

class SpeechQueue {
 public:
  explicit SpeechQueue(double max_age_s) : max_age_s_(max_age_s) {}

  // What the offer means for the phrase being spoken (`speaking`, if any): cut it (why), or
  // let it go on. Superseded waiting phrases are reported in *dropped.
  std::optional<DropWhy> Offer(const Utterance& u, const std::optional<Utterance>& speaking,
                               std::vector<Dropped>* dropped);
  // The doorway's phrases are dropped; the returned value says whether the one being spoken
  // is among them (cut it).
  bool Withdraw(int doorway, const std::optional<Utterance>& speaking,
                std::vector<Dropped>* dropped);
  // A doorway phrase cut by a safety message waits to be said again (if still fresh then).
  void Requeue(const Utterance& u);
  bool empty() const { return waiting_.empty(); }
  // The next phrase to begin at now_s: stale ones are dropped on the way.
  std::optional<Utterance> Next(double now_s, std::vector<Dropped>* dropped);
  // Whether a phrase begun at decided-time `u.decided_s` would be stale at now_s.
  std::optional<DropWhy> Stale(const Utterance& u, double now_s) const;

  const std::deque<Utterance>& waiting() const { return waiting_; }

 private:
  double max_age_s_;
  std::deque<Utterance> waiting_;
};

}  // namespace lintel::speech
