// When a refused candidate is measured again: a weak refusal (far off, or too few laser
// returns) waits for the chair to come nearer and does not lengthen the backoff; a firm one
// doubles it. And the two box rules the loop uses with them.
#include "core/loop/retry_policy.h"

#include <gtest/gtest.h>

namespace lintel::loop {
namespace {

Verification Refused(VerifyOutcome outcome, double distance_m, double walls_angle_deg = 0) {
  Verification v;
  v.outcome = outcome;
  v.distance_m = distance_m;
  v.walls_angle_deg = walls_angle_deg;
  return v;
}

TEST(RetryPolicy, WeakIsFarOffOrTooFewReturnsWithinAnnouncingRange) {
  const LoopParams p;  // far_m 3, announce_max_m 5
  EXPECT_TRUE(WeakRefusal(Refused(VerifyOutcome::kFewReturns, 2.0), p));  // a dark leaf
  EXPECT_TRUE(WeakRefusal(Refused(VerifyOutcome::kWidth, 4.2), p));       // far off
  EXPECT_TRUE(WeakRefusal(Refused(VerifyOutcome::kInFront, 3.0), p));
  EXPECT_FALSE(WeakRefusal(Refused(VerifyOutcome::kInFront, 2.9), p));  // a cabinet, near
  EXPECT_FALSE(WeakRefusal(Refused(VerifyOutcome::kFlush, 1.5), p));
  EXPECT_FALSE(WeakRefusal(Refused(VerifyOutcome::kFewReturns, 5.5), p));  // never announced
  EXPECT_FALSE(WeakRefusal(Refused(VerifyOutcome::kNotOneWall, 0), p));    // no distance
  Verification ok = Refused(VerifyOutcome::kVerified, 4);
  ok.verified = true;
  EXPECT_FALSE(WeakRefusal(ok, p));
}

TEST(RetryPolicy, AWeakRefusalIsTriedAgainOnceTheChairIsNearer) {
  LoopParams p;  // reverify_s 1.5, retry_nearer 0.2, chair_speed 0.8 m/s
  Track t;
  NoteRefusal(&t, Refused(VerifyOutcome::kFewReturns, 4.0), p);
  EXPECT_EQ(t.failures, 1);
  EXPECT_DOUBLE_EQ(t.weak_m, 4.0);
  EXPECT_DOUBLE_EQ(RetryWait(t, p), 0.2 * 4.0 / 0.8);  // 0.8 m nearer: 1 s
  // More weak refusals do not lengthen it, and nearer the wait is shorter.
  NoteRefusal(&t, Refused(VerifyOutcome::kFewReturns, 3.2), p);
  NoteRefusal(&t, Refused(VerifyOutcome::kWidth, 3.1), p);
  EXPECT_EQ(t.failures, 1);
  EXPECT_DOUBLE_EQ(RetryWait(t, p), 0.2 * 3.1 / 0.8);
  // Never longer than the backoff; off, or without a chair speed, it is the backoff.
  t.weak_m = 20;
  EXPECT_DOUBLE_EQ(RetryWait(t, p), p.reverify_s);
  t.weak_m = 4;
  p.retry_nearer = 0;
  EXPECT_DOUBLE_EQ(RetryWait(t, p), p.reverify_s);
  p.retry_nearer = 0.2;
  p.chair_speed = 0;
  EXPECT_DOUBLE_EQ(RetryWait(t, p), p.reverify_s);
}

TEST(RetryPolicy, AFirmRefusalDoublesTheWaitFromTheSecondOn) {
  const LoopParams p;
  Track t;
  NoteRefusal(&t, Refused(VerifyOutcome::kFewReturns, 4.0), p);  // weak first
  NoteRefusal(&t, Refused(VerifyOutcome::kInFront, 2.0), p);     // then a cabinet, near
  EXPECT_EQ(t.failures, 2);
  EXPECT_DOUBLE_EQ(t.weak_m, 0);
  EXPECT_DOUBLE_EQ(RetryWait(t, p), 2 * p.reverify_s);
  NoteRefusal(&t, Refused(VerifyOutcome::kFlushThrough, 0), p);
  EXPECT_DOUBLE_EQ(RetryWait(t, p), 4 * p.reverify_s);
  t.failures = 40;  // capped at 32 times
  EXPECT_DOUBLE_EQ(RetryWait(t, p), 32 * p.reverify_s);
}

TEST(RetryPolicy, FacingWallsSpanTheCorridor) {
  EXPECT_TRUE(SpansCorridor(Refused(VerifyOutcome::kNotOneWall, 0, 179.8)));
  EXPECT_FALSE(SpansCorridor(Refused(VerifyOutcome::kNotOneWall, 0, 90)));   // a corner
  EXPECT_FALSE(SpansCorridor(Refused(VerifyOutcome::kNotOneWall, 0, 1.2)));  // offset only
  EXPECT_FALSE(SpansCorridor(Refused(VerifyOutcome::kNoWall, 0, 179.8)));
}

TEST(RetryPolicy, ColumnsInsideIsTheBoxsOwnShare) {
  const cv::Rect2f span(100, 100, 100, 200);
  EXPECT_FLOAT_EQ(ColumnsInside({120, 0, 40, 50}, span), 1.f);  // rows do not matter
  EXPECT_FLOAT_EQ(ColumnsInside({180, 100, 40, 200}, span), 0.5f);
  EXPECT_FLOAT_EQ(ColumnsInside({50, 100, 400, 200}, span), 0.25f);
  EXPECT_FLOAT_EQ(ColumnsInside({300, 100, 40, 200}, span), 0.f);
}

TEST(RetryPolicy, NearestOverSameRowsTakesTheClosestColumnWithinAWidth) {
  const cv::Rect2f box(200, 50, 60, 400);  // centre column 230
  const std::vector<cv::Rect2f> boxes = {
      {260, 40, 50, 420},  // centre 285: 55 px off, same rows
      {215, 440, 40, 40},  // centre 235, but its rows barely meet the box's
      {100, 60, 50, 380},  // centre 125: beyond a width
  };
  const auto near = NearestOverSameRows(box, boxes);
  ASSERT_TRUE(near);
  EXPECT_EQ(*near, boxes[0]);
  EXPECT_FALSE(NearestOverSameRows(box, {boxes[1], boxes[2]}));
  EXPECT_FALSE(NearestOverSameRows(box, {}));
}

}  // namespace
}  // namespace lintel::loop
