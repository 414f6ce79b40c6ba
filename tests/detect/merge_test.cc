// Merge rules: the thesis's cases (and defects) and the collinear replacements.
#include <gtest/gtest.h>

#include "core/detect/collinear_merge.h"
#include "core/detect/thesis_seq.h"
#include "core/detect/thesis_stages.h"

namespace lintel {
namespace {

// A Hough line as the thesis receives it: (x1, y1, x2, y2), any end order.
cv::Vec4i L(int x1, int y1, int x2, int y2) { return {x1, y1, x2, y2}; }

TEST(SeqModel, RemoveShiftsTheShorterHalfLikeCvSeqRemove) {
  SeqModel<int> seq({10, 11, 12, 13, 14, 15});
  const size_t last = seq.Address(5);
  seq.Remove(1);  // front half: elements before shift right, start moves
  EXPECT_EQ(seq.Items(), (std::vector<int>{10, 12, 13, 14, 15}));
  EXPECT_EQ(seq.Address(0), 1u);
  seq.Remove(3);  // back half: elements after shift left, the old last slot keeps its value
  EXPECT_EQ(seq.Items(), (std::vector<int>{10, 12, 13, 15}));
  EXPECT_EQ(seq.AtAddress(last), 15);
}

TEST(ThesisVerticals, FiltersNonVerticalAndPutsBottomFirst) {
  const auto v = ThesisVerticals({L(10, 20, 11, 120), L(50, 150, 90, 20)}, 4, 2, 7, 85, false);
  ASSERT_EQ(v.raw.size(), 1u);
  EXPECT_EQ(v.raw[0].a, cv::Point2f(11, 120));  // bottom first
  EXPECT_EQ(v.raw[0].b, cv::Point2f(10, 20));
}

TEST(ThesisVerticals, DominatedLineIsAbsorbed) {
  // Same column, the right one lies inside the left one.
  const auto v = ThesisVerticals({L(40, 10, 40, 200), L(41, 50, 41, 150), L(200, 30, 200, 190)}, 4,
                                 2, 7, 85, false);
  ASSERT_EQ(v.merged.size(), 2u);
  EXPECT_EQ(v.merged[0].b.y, 10);
  EXPECT_EQ(v.merged[0].a.y, 200);
}

TEST(ThesisVerticals, CloseLinesAreJoinedAndFarOnesAreNot) {
  // Gap of 6 rows (joined, VGAP 7), then a pair with a gap of 20 rows (kept apart).
  const auto v = ThesisVerticals(
      {L(40, 10, 40, 100), L(41, 106, 41, 200), L(150, 10, 150, 60), L(151, 80, 151, 200)}, 4, 2, 7,
      240, false);
  ASSERT_EQ(v.merged.size(), 3u);
  EXPECT_EQ(v.merged[0].b.y, 10);
  EXPECT_EQ(v.merged[0].a.y, 200);
}

TEST(ThesisVerticals, TopTooLowIsDroppedAndLowestTopIsTheLowestKeptTop) {
  const auto v = ThesisVerticals({L(40, 30, 40, 200), L(120, 70, 120, 220), L(200, 100, 200, 230)},
                                 4, 2, 7, 85, false);
  ASSERT_EQ(v.merged.size(), 2u);
  EXPECT_EQ(v.lowest_top, 70);
}

TEST(ThesisVerticals, LowestTopBugReadsTheStaleSlot) {
  // The stale pointer is the last slot of the filtered sequence, which after sorting holds
  // the rightmost line (top 100, itself dropped as too low): lowestTop becomes 100 rather
  // than 70. With the line at x=200 high instead, the bug would be invisible.
  const auto buggy = ThesisVerticals(
      {L(40, 30, 40, 200), L(120, 70, 120, 220), L(200, 100, 200, 230)}, 4, 2, 7, 85, true);
  EXPECT_EQ(buggy.lowest_top, 100);
}

TEST(ThesisHorizontalMerge, JoinsOnLeftRowsOnlyAsInFigure412) {
  // Two lines whose left ends are 3 rows apart but whose slopes differ: the thesis joins them
  // into one line from (0, 50) to (100, 80); the collinear merge keeps them apart.
  const Segments raw = {{{0, 50}, {60, 50}}, {{58, 53}, {100, 80}}};
  const Segments thesis = ThesisHorizontalMerge(raw, 5, 4);
  ASSERT_EQ(thesis.size(), 1u);
  EXPECT_EQ(thesis[0].a, cv::Point2f(0, 50));
  EXPECT_EQ(thesis[0].b, cv::Point2f(100, 80));
  EXPECT_EQ(MergeHorizontalCollinear(raw, 5, 3).size(), 2u);
}

TEST(CollinearMerge, JoinsBrokenLintelAndBrokenJamb) {
  const Segments lintel = {{{10, 40}, {60, 45}}, {{64, 45.4f}, {120, 51}}};
  const Segments h = MergeHorizontalCollinear(lintel, 5, 2);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR(h[0].a.x, 10, 0.5);
  EXPECT_NEAR(h[0].b.x, 120, 0.5);
  const Segments jamb = {{{30, 200}, {30, 120}}, {{30.5f, 114}, {31, 20}}, {{90, 200}, {90, 20}}};
  const Segments v = MergeVerticalCollinear(jamb, 2, 7);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0].b.y, 20, 0.5);
  EXPECT_NEAR(v[0].a.y, 200, 0.5);
}

TEST(CollinearMerge, ParallelNeighboursStaySeparate) {
  const Segments jamb = {{{30, 200}, {30, 20}}, {{34, 200}, {34, 20}}};
  EXPECT_EQ(MergeVerticalCollinear(jamb, 2, 7).size(), 2u);
}

TEST(ThesisMatch, FirstFittingLeftJambOnly) {
  const Segments v = {{{20, 200}, {20, 30}}, {{100, 200}, {100, 32}}};
  const Segments h = {{{22, 28}, {98, 30}}};
  const auto doors = ThesisMatch(v, h, 13, 12);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_EQ(doors[0].left_jamb.b.x, 20);
  EXPECT_TRUE(ThesisMatch(v, {{{22, 60}, {98, 60}}}, 13, 12).empty());  // lintel too far
}

}  // namespace
}  // namespace lintel
