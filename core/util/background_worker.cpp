#include "core/util/background_worker.h"

#include "core/util/guarded.h"

namespace lintel {

BackgroundWorker::BackgroundWorker(std::string name, int lanes)
    : name_(std::move(name)), waiting_(size_t(lanes < 1 ? 1 : lanes)) {
  thread_ = std::thread([this] { Loop(); });
}

BackgroundWorker::~BackgroundWorker() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
    cancel_ = true;
    for (auto& w : waiting_) w.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void BackgroundWorker::Post(int lane, Job job, Preempt preempt) {
  {
    std::lock_guard lock(mu_);
    waiting_.at(size_t(lane)) = Queued{std::move(job), false};
    if (running_lane_ >= 0 &&
        (preempt == Preempt::kAny || (preempt == Preempt::kSameLane && running_lane_ == lane)))
      cancel_ = true;
  }
  wake_.notify_all();
}

void BackgroundWorker::Cancel() {
  std::lock_guard lock(mu_);
  if (running_lane_ >= 0) cancel_ = true;
  for (auto& w : waiting_)
    if (w) w->cancelled = true;
}

void BackgroundWorker::Drop(int lane) {
  {
    std::lock_guard lock(mu_);
    waiting_.at(size_t(lane)).reset();
  }
  idle_.notify_all();
}

bool BackgroundWorker::Waiting(int lane) const {
  std::lock_guard lock(mu_);
  return waiting_.at(size_t(lane)).has_value();
}

bool BackgroundWorker::Busy() const {
  std::lock_guard lock(mu_);
  if (running_lane_ >= 0) return true;
  for (const auto& w : waiting_)
    if (w) return true;
  return false;
}

void BackgroundWorker::WaitIdle() {
  std::unique_lock lock(mu_);
  idle_.wait(lock, [&] {
    if (running_lane_ >= 0) return false;
    for (const auto& w : waiting_)
      if (w) return false;
    return true;
  });
}

void BackgroundWorker::Loop() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mu_);
      running_lane_ = -1;
      idle_.notify_all();
      size_t lane = 0;
      wake_.wait(lock, [&] {
        if (stop_) return true;
        for (lane = 0; lane < waiting_.size(); ++lane)
          if (waiting_[lane]) return true;
        return false;
      });
      if (stop_) return;
      job = std::move(waiting_[lane]->job);
      // A cancel meant for the job before does not reach this one; one meant for it does.
      cancel_ = waiting_[lane]->cancelled;
      waiting_[lane].reset();
      running_lane_ = int(lane);
    }
    const JobControl control(&cancel_, job.progress);
    RunGuarded(
        name_,
        [&] {
          FaultPoint(name_.c_str());
          if (job.run) job.run(control);
        },
        job.failed);
  }
}

}  // namespace lintel
