#include "core/speech/speech_queue.h"

#include <gtest/gtest.h>

namespace lintel::speech {
namespace {

Utterance Door(int id, double t, double distance_m, double bearing_deg = 30) {
  Utterance u;
  u.id = uint64_t(100 * id + t);
  u.doorway = id;
  u.decided_s = t;
  u.news = {distance_m, bearing_deg, 0.9};
  u.chair_speed = 0.8;
  return u;
}

Utterance Safety(SafetyMessage m, double t) {
  Utterance u;
  u.priority = Priority::kSafety;
  u.safety = m;
  u.decided_s = t;
  return u;
}

TEST(SpeechQueue, ASafetyMessageCutsADoorwayPhraseAndGoesFirst) {
  SpeechQueue q(3);
  std::vector<Dropped> dropped;
  EXPECT_FALSE(q.Offer(Door(1, 0, 3), std::nullopt, &dropped));
  EXPECT_FALSE(q.Offer(Door(2, 0, 4), std::nullopt, &dropped));
  const auto cut = q.Offer(Safety(SafetyMessage::kControllerLost, 0.1), Door(3, 0, 2), &dropped);
  EXPECT_EQ(cut, DropWhy::kCutBySafety);
  EXPECT_EQ(q.Next(0.1, &dropped)->priority, Priority::kSafety);
  // The same safety message is not queued twice, and it does not cut another safety message.
  EXPECT_FALSE(q.Offer(Safety(SafetyMessage::kLaserFault, 0.2), std::nullopt, &dropped));
  EXPECT_FALSE(q.Offer(Safety(SafetyMessage::kLaserFault, 0.3),
                       Safety(SafetyMessage::kCameraStalled, 0.3), &dropped));
  EXPECT_EQ(q.waiting().size(), 3u);
}

TEST(SpeechQueue, NewerNewsOfADoorwayReplacesItsOlderPhrase) {
  SpeechQueue q(3);
  std::vector<Dropped> dropped;
  q.Offer(Door(1, 0, 3), std::nullopt, &dropped);
  q.Offer(Door(1, 0.5, 2.5), std::nullopt, &dropped);
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].why, DropWhy::kSuperseded);
  EXPECT_EQ(q.waiting().size(), 1u);
  // ...and cuts it while it is being said; news of another doorway waits its turn.
  EXPECT_EQ(q.Offer(Door(1, 1, 2), Door(1, 0.5, 2.5), &dropped), DropWhy::kSuperseded);
  EXPECT_FALSE(q.Offer(Door(2, 1, 2), Door(1, 1, 2), &dropped));
}

TEST(SpeechQueue, TheNearestDoorwayGoesFirstWhereItIsNow) {
  SpeechQueue q(5);
  std::vector<Dropped> dropped;
  q.Offer(Door(1, 0, 4), std::nullopt, &dropped);
  q.Offer(Door(2, 0.5, 3), std::nullopt, &dropped);
  EXPECT_EQ(q.Next(1, &dropped)->doorway, 2);
  EXPECT_EQ(q.Next(1, &dropped)->doorway, 1);
  EXPECT_FALSE(q.Next(1, &dropped));
}

TEST(SpeechQueue, StaleNewsIsDroppedNotSaidLate) {
  SpeechQueue q(3);
  std::vector<Dropped> dropped;
  q.Offer(Door(1, 0, 2, 0), std::nullopt, &dropped);   // 2 m ahead: passed after 2.5 s at 0.8 m/s
  q.Offer(Door(2, 0, 10, 0), std::nullopt, &dropped);  // far off: too old after 3 s
  EXPECT_FALSE(q.Next(3.1, &dropped));
  ASSERT_EQ(dropped.size(), 2u);
  EXPECT_EQ(dropped[0].why, DropWhy::kPassed);
  EXPECT_EQ(dropped[1].why, DropWhy::kTooOld);
}

TEST(SpeechQueue, AWithdrawnDoorwayIsDroppedAndCut) {
  SpeechQueue q(3);
  std::vector<Dropped> dropped;
  q.Offer(Door(1, 0, 3), std::nullopt, &dropped);
  q.Offer(Door(2, 0, 3), std::nullopt, &dropped);
  EXPECT_FALSE(q.Withdraw(1, Door(2, 0, 3), &dropped));
  EXPECT_TRUE(q.Withdraw(2, Door(2, 0, 3), &dropped));
  ASSERT_EQ(dropped.size(), 2u);
  EXPECT_EQ(dropped[0].why, DropWhy::kWithdrawn);
  EXPECT_TRUE(q.empty());
}

TEST(Utterance, ADoorwayIsFollowedAtTheChairsSpeed) {
  const Utterance u = Door(1, 10, 2, 90);  // 2 m to the left, beside the chair
  EXPECT_NEAR(u.NewsAt(10).distance_m, 2, 1e-9);
  EXPECT_FALSE(u.PassedBy(10));
  EXPECT_TRUE(u.PassedBy(10.01));  // z was 0: any forward motion passes it
  const Utterance ahead = Door(2, 0, 4, 0);
  EXPECT_NEAR(ahead.NewsAt(2.5).distance_m, 2, 1e-9);
}

}  // namespace
}  // namespace lintel::speech
