// The one way Lintel runs work off the UI thread: a worker thread that runs posted jobs one at
// a time. A job can be cancelled (its body polls JobControl::cancelled()), reports progress
// (JobControl::Progress), and an exception from it becomes its `failed` message ("NAME: WHAT",
// as RunGuarded) while the worker goes on with the next job. The destructor cancels the running
// job, drops the waiting ones and joins, so no job outlives what it works on.
//
// Jobs wait in lanes, at most one per lane: a newer job replaces the one waiting in its lane
// (the latest slider position wins and nothing queues up), and the lowest lane goes first (a
// source is opened, or a set loaded, before it is read). One-shot users (the calibration fit,
// the tune dialog) post to lane 0; the pipeline worker and the metrics engine keep a stream of
// requests in two lanes.
//
// Every job starts at FaultPoint(name), so a test can make any worker's next job throw.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace lintel {

// What a running job sees: whether it should stop, and where its progress goes.
class JobControl {
 public:
  JobControl(const std::atomic<bool>* cancel, std::function<void(int, int)> progress)
      : cancel_(cancel), progress_(std::move(progress)) {}
  bool cancelled() const { return cancel_->load(std::memory_order_relaxed); }
  // For APIs that take a flag (the tuner, the set evaluation).
  const std::atomic<bool>* cancel_flag() const { return cancel_; }
  void Progress(int done, int total) const {
    if (progress_) progress_(done, total);
  }

 private:
  const std::atomic<bool>* cancel_;
  std::function<void(int, int)> progress_;
};

struct Job {
  std::function<void(const JobControl&)> run;
  // Both are called on the worker thread; a Qt user re-posts them to its own (PostToUi).
  std::function<void(int done, int total)> progress;
  std::function<void(const std::string& message)> failed;
};

// Which running job a Post cancels, besides replacing the job waiting in its lane.
enum class Preempt {
  kNone,      // the running job finishes (a frame is cheap; its result is still shown)
  kSameLane,  // a job of the same lane gives way (an evaluation for older parameters)
  kAny,       // whatever runs gives way (a new set replaces the one being evaluated or loaded)
};

class BackgroundWorker {
 public:
  explicit BackgroundWorker(std::string name, int lanes = 1);
  ~BackgroundWorker();
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;

  void Post(int lane, Job job, Preempt preempt = Preempt::kNone);
  // The running job's cancelled() turns true, and so does that of every job already waiting
  // (each still runs, sees it at once and ends as cancelled: its user hears back as always).
  void Cancel();
  void Drop(int lane);  // the job waiting in `lane`, if any, never runs
  bool Waiting(int lane) const;
  bool Busy() const;  // a job runs or waits
  // Blocks until no job runs or waits (the thread stays for the next Post).
  void WaitIdle();
  const std::string& name() const { return name_; }

 private:
  void Loop();

  const std::string name_;
  mutable std::mutex mu_;
  std::condition_variable wake_, idle_;
  struct Queued {
    Job job;
    bool cancelled = false;
  };
  std::vector<std::optional<Queued>> waiting_;  // by lane
  int running_lane_ = -1;                       // -1: none
  bool stop_ = false;
  std::atomic<bool> cancel_{false};
  std::thread thread_;  // last: started once the rest is built
};

}  // namespace lintel
