// The loop runner's summary arithmetic, from typed events (issue 16): what it counts and how.
#include "core/loop/session_tally.h"

#include <gtest/gtest.h>

namespace lintel::loop {
namespace {

TEST(SessionTally, PercentilesAreNearestRankOfTheSortedValues) {
  EXPECT_EQ(Percentile({}, 0.5), 0);
  EXPECT_EQ(Percentile({4, 1, 3, 2}, 0.5), 3);  // rank round(1.5) = 2 of 1 2 3 4
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(Percentile(v, 0.95), 19);  // rank round(18.05) = 18
  EXPECT_EQ(Percentile(v, 1.0), 20);
  EXPECT_EQ(Percentile(v, 0.0), 1);
  const LatencyStats s = LatencyStats::Of(v);
  EXPECT_EQ(s.n, 20u);
  EXPECT_EQ(s.median, 11);  // rank round(9.5) = 10
  EXPECT_EQ(s.ToJson()["p95"], 19);
}

TEST(SessionTally, CountsVerificationsAndFaultsByKindFromTheEvents) {
  SessionTally t;
  VerifyEvent yes;
  yes.verified = true;
  yes.outcome = VerifyOutcome::kVerified;
  VerifyEvent no;
  no.outcome = VerifyOutcome::kInFront;
  VerifyEvent timed_out;
  timed_out.end = VerifyEnd::kTimedOut;
  for (const VerifyEvent& v : {yes, no, timed_out, yes}) t.OnEvent({1.0, v});
  t.OnEvent({2.0, FaultEvent{FaultKind::kControllerLost, "controller link lost"}});
  t.OnEvent({3.0, FaultEvent{FaultKind::kControllerLost, "controller link lost"}});
  t.OnEvent({4.0, FaultEvent{FaultKind::kCameraStalled, "camera stalled: no frame for 700 ms"}});
  t.OnEvent({5.0, SkipEvent{SkipWhy::kDutyLimit, {}, 0.2}});  // not a fault
  t.OnFault("laser on without a command");
  EXPECT_EQ(t.verifications, 4);
  EXPECT_EQ(t.verified, 2);
  EXPECT_EQ(t.faults, 4);
  EXPECT_EQ(t.fault_kinds["controller link lost"], 2);
  EXPECT_EQ(t.fault_kinds["camera stalled"], 1);
  EXPECT_EQ(t.fault_kinds["laser on without a command"], 1);
}

TEST(SessionTally, LatenciesAreKeptApartForCentredAnnouncementsAndGloveWaits) {
  SessionTally t;
  Announcement ahead, centred, waited;
  centred.centred = true;
  waited.waited_s = 0.4;
  t.OnAnnounced(ahead, 120);
  t.OnAnnounced(centred, 640);
  t.OnAnnounced(waited, 150);
  EXPECT_EQ(t.announcements, 3);
  EXPECT_EQ(t.latencies_ms, (std::vector<double>{120, 150}));
  EXPECT_EQ(t.centred_ms, (std::vector<double>{640}));
  EXPECT_EQ(t.glove_wait_ms, (std::vector<double>{400}));
}

}  // namespace
}  // namespace lintel::loop
