#include "core/speech/speech_queue.h"

#include <algorithm>

namespace lintel::speech {

const char* DropWhyText(DropWhy why) {
  switch (why) {
    case DropWhy::kSuperseded:
      return "newer news of the same doorway";
    case DropWhy::kWithdrawn:
      return "the doorway failed a later verification";
    case DropWhy::kPassed:
      return "the chair has passed the doorway";
    case DropWhy::kTooOld:
      return "older than notify.max_age_s";
    case DropWhy::kCutBySafety:
      return "a safety message came first";
  }
  return "";
}

std::optional<DropWhy> SpeechQueue::Offer(const Utterance& u,
                                          const std::optional<Utterance>& speaking,
                                          std::vector<Dropped>* dropped) {
  if (u.priority == Priority::kSafety) {
    const bool queued = std::any_of(waiting_.begin(), waiting_.end(), [&](const Utterance& w) {
      return w.priority == Priority::kSafety && w.safety == u.safety;
    });
    const bool saying =
        speaking && speaking->priority == Priority::kSafety && speaking->safety == u.safety;
    if (!queued && !saying) {
      // After the safety messages already waiting, before every doorway phrase.
      const auto at = std::find_if(waiting_.begin(), waiting_.end(), [](const Utterance& w) {
        return w.priority != Priority::kSafety;
      });
      waiting_.insert(at, u);
    }
    if (speaking && speaking->priority == Priority::kDoorway) return DropWhy::kCutBySafety;
    return std::nullopt;
  }
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (it->priority == Priority::kDoorway && it->doorway == u.doorway) {
      dropped->push_back({*it, DropWhy::kSuperseded});
      it = waiting_.erase(it);
    } else {
      ++it;
    }
  }
  waiting_.push_back(u);
  if (speaking && speaking->priority == Priority::kDoorway && speaking->doorway == u.doorway)
    return DropWhy::kSuperseded;
  return std::nullopt;
}

void SpeechQueue::Requeue(const Utterance& u) {
  // After the safety message that cut it, before the other doorways' news.
  const auto at = std::find_if(waiting_.begin(), waiting_.end(),
                               [](const Utterance& w) { return w.priority != Priority::kSafety; });
  waiting_.insert(at, u);
}

bool SpeechQueue::Withdraw(int doorway, const std::optional<Utterance>& speaking,
                           std::vector<Dropped>* dropped) {
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (it->doorway == doorway) {
      dropped->push_back({*it, DropWhy::kWithdrawn});
      it = waiting_.erase(it);
    } else {
      ++it;
    }
  }
  return speaking && speaking->doorway == doorway;
}

std::optional<DropWhy> SpeechQueue::Stale(const Utterance& u, double now_s) const {
  if (u.priority != Priority::kDoorway) return std::nullopt;
  if (u.PassedBy(now_s)) return DropWhy::kPassed;
  if (now_s - u.decided_s > max_age_s_) return DropWhy::kTooOld;
  return std::nullopt;
}

std::optional<Utterance> SpeechQueue::Next(double now_s, std::vector<Dropped>* dropped) {
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (auto why = Stale(*it, now_s)) {
      dropped->push_back({*it, *why});
      it = waiting_.erase(it);
    } else {
      ++it;
    }
  }
  if (waiting_.empty()) return std::nullopt;
  // Safety messages in order of offer; then the nearest doorway (where it is now).
  auto pick = waiting_.begin();
  if (pick->priority != Priority::kSafety) {
    pick = std::min_element(waiting_.begin(), waiting_.end(),
                            [&](const Utterance& a, const Utterance& b) {
                              return a.NewsAt(now_s).distance_m < b.NewsAt(now_s).distance_m;
                            });
  }
  Utterance u = *pick;
  waiting_.erase(pick);
  return u;
}

}  // namespace lintel::speech
