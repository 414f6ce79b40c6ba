// The one duty-window arithmetic of the loop and the laser account.
#include "core/loop/duty_window.h"

#include <gtest/gtest.h>

#include <deque>

namespace lintel::loop {
namespace {

TEST(DutyWindow, OnTimeCountsOnlyWhatLiesInsideTheWindow) {
  const std::deque<std::pair<double, double>> spans = {{0, 1}, {2, 4}, {9, 12}};
  EXPECT_DOUBLE_EQ(OnTimeIn(spans, 0, 10), 1 + 2 + 1);
  EXPECT_DOUBLE_EQ(OnTimeIn(spans, 0.5, 3), 0.5 + 1);
  EXPECT_DOUBLE_EQ(OnTimeIn(spans, 5, 8), 0);
  EXPECT_DOUBLE_EQ(OnTimeIn(spans, 11, 20), 1);
}

TEST(DutyWindow, MaxDutyIsTheWorstWindowAnywhereInTheRun) {
  // 1 s on at 0 and 1 s on at 3.5: a 5 s window starting at 0 holds both (40%), any window
  // holding one of them alone 20%.
  EXPECT_DOUBLE_EQ(MaxDuty({{0, 1}, {3.5, 4.5}}, 5), 0.4);
  EXPECT_DOUBLE_EQ(MaxDuty({{0, 1}, {6, 7}}, 5), 0.2);
  // The worst window is where it ends at a span's end (the span at 10-12 with the one at 8).
  EXPECT_DOUBLE_EQ(MaxDuty({{0, 0.5}, {8, 9}, {10, 12}}, 4), 0.75);
  EXPECT_DOUBLE_EQ(MaxDuty({{0, 1}}, 0), 0);
  EXPECT_DOUBLE_EQ(MaxDuty({}, 5), 0);
}

}  // namespace
}  // namespace lintel::loop
