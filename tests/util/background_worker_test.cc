// The one background-job helper (issue 27): lanes where the newest job replaces the waiting one,
// cancel (also of a job not started yet), preemption by lane, progress, an exception shown as
// the job's message with the worker going on, a fault point per worker, and a destructor that
// stops the running job and joins. No sleeps: a job that must be "in progress" blocks on a gate
// the test opens, and the test waits on WaitIdle or on a future.
#include "core/util/background_worker.h"

#include <gtest/gtest.h>

#include <future>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/util/guarded.h"

namespace lintel {
namespace {

// A gate a job waits at until the test opens it (or the job is cancelled).
class Gate {
 public:
  void Open() {
    {
      std::lock_guard lock(mu_);
      open_ = true;
    }
    cv_.notify_all();
  }
  // Waits until open or cancelled; true when opened. Polls the cancel flag in short waits
  // because a cancel does not notify the gate (the worker knows nothing of it).
  bool Pass(const JobControl& control) {
    std::unique_lock lock(mu_);
    while (!open_) {
      if (control.cancelled()) return false;
      cv_.wait_for(lock, std::chrono::milliseconds(1));
    }
    return true;
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool open_ = false;
};

// A log of what ran, in order, shared by the jobs of a test.
struct Log {
  std::mutex mu;
  std::vector<std::string> lines;
  void Add(const std::string& s) {
    std::lock_guard lock(mu);
    lines.push_back(s);
  }
};

Job Logging(Log* log, std::string name) {
  return {
      [log, name](const JobControl& c) { log->Add(name + (c.cancelled() ? "-cancelled" : "")); },
      {},
      [log, name](const std::string& m) { log->Add(name + " failed: " + m); }};
}

// Posts a job that waits at `gate` (logging whether it passed or was cancelled) and returns
// once it runs: the job is then certainly in progress.
void StartBlocking(BackgroundWorker& worker, int lane, Log* log, std::string name, Gate* gate) {
  auto started = std::make_shared<std::promise<void>>();  // the job may outlive this call's frame
  std::future<void> running = started->get_future();
  worker.Post(lane, {[=](const JobControl& c) {
                       started->set_value();
                       log->Add(name + (gate->Pass(c) ? "-passed" : "-cancelled"));
                     },
                     {},
                     {}});
  running.wait();
}

TEST(BackgroundWorker, RunsAJobWithProgressAndGoesIdle) {
  BackgroundWorker worker("test");
  std::vector<std::pair<int, int>> seen;
  worker.Post(0, {[](const JobControl& c) {
                    for (int i = 1; i <= 3; ++i) c.Progress(i, 3);
                  },
                  [&seen](int done, int total) { seen.emplace_back(done, total); },
                  {}});
  worker.WaitIdle();
  EXPECT_FALSE(worker.Busy());
  EXPECT_EQ(seen, (std::vector<std::pair<int, int>>{{1, 3}, {2, 3}, {3, 3}}));
}

TEST(BackgroundWorker, AnExceptionIsTheJobsMessageAndTheWorkerGoesOn) {
  BackgroundWorker worker("fit");
  Log log;
  worker.Post(0, {[](const JobControl&) { throw std::runtime_error("singular matrix"); },
                  {},
                  [&log](const std::string& m) { log.Add(m); }});
  worker.WaitIdle();
  worker.Post(0, Logging(&log, "next"));
  worker.WaitIdle();
  EXPECT_EQ(log.lines, (std::vector<std::string>{"fit: singular matrix", "next"}));
}

TEST(BackgroundWorker, AnArmedFaultFailsTheNextJobOfThatWorkerOnly) {
  BackgroundWorker worker("fault test worker");
  Log log;
  ArmFault("fault test worker");
  worker.Post(0, Logging(&log, "first"));
  worker.WaitIdle();
  worker.Post(0, Logging(&log, "second"));
  worker.WaitIdle();
  ASSERT_EQ(log.lines.size(), 2u);
  EXPECT_EQ(log.lines[0],
            "first failed: fault test worker: injected fault in the fault test worker");
  EXPECT_EQ(log.lines[1], "second");
}

TEST(BackgroundWorker, TheNewestJobOfALaneReplacesTheWaitingOneAndLowerLanesGoFirst) {
  BackgroundWorker worker("lanes", 2);
  Log log;
  Gate gate;
  StartBlocking(worker, 1, &log, "running", &gate);
  worker.Post(1, Logging(&log, "frame 1"));
  worker.Post(1, Logging(&log, "frame 2"));  // replaces frame 1: it never runs
  worker.Post(0, Logging(&log, "open"));     // posted last, runs first
  EXPECT_TRUE(worker.Waiting(0));
  EXPECT_TRUE(worker.Waiting(1));
  gate.Open();
  worker.WaitIdle();
  EXPECT_EQ(log.lines, (std::vector<std::string>{"running-passed", "open", "frame 2"}));
}

TEST(BackgroundWorker, DropForgetsTheWaitingJob) {
  BackgroundWorker worker("drop", 2);
  Log log;
  Gate gate;
  StartBlocking(worker, 0, &log, "running", &gate);
  worker.Post(1, Logging(&log, "stale frame"));
  worker.Drop(1);
  EXPECT_FALSE(worker.Waiting(1));
  gate.Open();
  worker.WaitIdle();
  EXPECT_EQ(log.lines, (std::vector<std::string>{"running-passed"}));
}

TEST(BackgroundWorker, PreemptionCancelsOnlyTheRunningJobItNames) {
  BackgroundWorker worker("preempt", 2);
  Log log;
  {  // a load (lane 0) runs: a newer evaluation (lane 1, kSameLane) does not stop it
    Gate gate;
    StartBlocking(worker, 0, &log, "load", &gate);
    worker.Post(1, Logging(&log, "evaluate"), Preempt::kSameLane);
    gate.Open();
    worker.WaitIdle();
  }
  {  // an evaluation runs: a newer evaluation stops it
    Gate gate;
    StartBlocking(worker, 1, &log, "old evaluate", &gate);
    worker.Post(1, Logging(&log, "new evaluate"), Preempt::kSameLane);
    worker.WaitIdle();
  }
  {  // an evaluation runs: a new set (lane 0, kAny) stops it
    Gate gate;
    StartBlocking(worker, 1, &log, "evaluate again", &gate);
    worker.Post(0, Logging(&log, "new set"), Preempt::kAny);
    worker.WaitIdle();
  }
  EXPECT_EQ(log.lines,
            (std::vector<std::string>{"load-passed", "evaluate", "old evaluate-cancelled",
                                      "new evaluate", "evaluate again-cancelled", "new set"}));
}

TEST(BackgroundWorker, CancelReachesARunningJobAndOneNotStartedYetButNotTheNext) {
  BackgroundWorker worker("cancel");
  Log log;
  Gate gate;
  StartBlocking(worker, 0, &log, "running", &gate);
  worker.Post(0, Logging(&log, "waiting"));
  worker.Cancel();  // both: the running one stops, the waiting one starts cancelled
  worker.WaitIdle();
  worker.Post(0, Logging(&log, "after"));
  worker.WaitIdle();
  EXPECT_EQ(log.lines,
            (std::vector<std::string>{"running-cancelled", "waiting-cancelled", "after"}));
}

TEST(BackgroundWorker, TheDestructorStopsTheRunningJobAndDropsTheWaiting) {
  Log log;
  Gate gate;  // never opened: only the cancel can end the job
  {
    BackgroundWorker worker("shutdown", 2);
    StartBlocking(worker, 0, &log, "running", &gate);
    worker.Post(1, Logging(&log, "waiting"));
  }  // joins here
  EXPECT_EQ(log.lines, (std::vector<std::string>{"running-cancelled"}));
}

}  // namespace
}  // namespace lintel
