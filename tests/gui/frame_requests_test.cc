// The bench's frame requests and timings without a window (app/gui/frame_requests.h): serials,
// an overtaken answer, the latency counted once per result, the interval between results; the
// clock is the test's.
#include "app/gui/frame_requests.h"

#include <QtTest>

namespace lintel {

class FrameRequestsTest : public QObject {
  Q_OBJECT

  static SteadyTime At(double ms) {
    return SteadyTime{} + std::chrono::microseconds(int64_t(ms * 1000));
  }
  static std::shared_ptr<WorkResult> Result(uint64_t serial, double requested_ms) {
    auto r = std::make_shared<WorkResult>();
    r->serial = serial;
    r->requested = At(requested_ms);
    return r;
  }

 private slots:
  void serialsGrowAndTheLastOneIsAwaited() {
    FrameRequests q;
    QCOMPARE(q.Issue(), uint64_t(1));
    QCOMPARE(q.Issue(), uint64_t(2));
    QVERIFY(!q.Settled());
    q.Shown(Result(1, 0), At(10));
    QVERIFY(!q.Settled());  // the answer to the first request, not the last
    q.Shown(Result(2, 5), At(20));
    QVERIFY(q.Settled());
  }

  void anOlderAnswerIsOvertaken() {
    FrameRequests q;
    q.Issue();
    q.Issue();
    q.Shown(Result(2, 0), At(10));
    QVERIFY(q.Overtaken(*Result(1, 0)));
    QVERIFY(!q.Overtaken(*Result(2, 0)));
    QVERIFY(!q.Overtaken(*Result(3, 0)));
  }

  void theLatencyIsCountedOncePerResultShown() {
    FrameRequests q;
    q.Issue();
    q.Shown(Result(1, 100), At(105));
    QVERIFY(!q.Painted(7, At(120)));  // not the result shown
    const auto latency = q.Painted(1, At(112.5));
    QVERIFY(latency);
    QCOMPARE(*latency, 12.5);         // request to every pane painted, ms
    QVERIFY(!q.Painted(1, At(130)));  // painted again: counted already
    QCOMPARE(q.last_latency_ms(), 12.5);
    QCOMPARE(q.MedianLatencyMs(), 12.5);
  }

  void theFrameRateComesFromShownResultsAndAnUnreadFrameCountsNone() {
    FrameRequests q;
    q.Shown(Result(1, 0), At(0));
    q.Shown(Result(2, 0), At(40));
    q.Shown(Result(3, 0), At(60), /*counted=*/false);  // an unreadable frame
    q.Shown(Result(4, 0), At(100));
    // Intervals 40 and 60 (from 40 to 100: the unread frame neither ends nor starts one).
    QCOMPARE(q.MedianIntervalMs(), 60.0);
    QCOMPARE(q.shown()->serial, uint64_t(4));
  }
};

}  // namespace lintel

QTEST_MAIN(lintel::FrameRequestsTest)
#include "frame_requests_test.moc"
