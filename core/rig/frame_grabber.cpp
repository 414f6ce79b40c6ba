#include "core/rig/frame_grabber.h"

#include <chrono>
#include <cmath>

#include "core/sources/sim_source.h"
#include "core/util/guarded.h"

namespace lintel::loop {

double MonotonicS() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) / 1e9;
}

FrameGrabber::FrameGrabber(FrameSource* source, bool repeat)
    : source_(source), sim_(dynamic_cast<SimSource*>(source)), repeat_(repeat) {}

FrameGrabber::~FrameGrabber() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FrameGrabber::Start() {
  // A throw while reading or decoding ends the camera as a read error would: the loop sees
  // the camera end with the message, turns the laser off and says why.
  thread_ = GuardedThread(
      "frame grabber", [this] { Run(); },
      [this](const std::string& message) {
        std::lock_guard<std::mutex> lock(mu_);
        error_ = message;
        ended_ = true;
        cv_.notify_all();
      });
}

std::optional<Grabbed> FrameGrabber::Take(int timeout_ms) {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
               [&] { return slot_.has_value() || ended_; });
  std::optional<Grabbed> g = std::move(slot_);
  slot_.reset();
  return g;
}

bool FrameGrabber::ended() const {
  std::lock_guard<std::mutex> lock(mu_);
  return ended_ && !slot_;
}

std::string FrameGrabber::error() const {
  std::lock_guard<std::mutex> lock(mu_);
  return error_;
}

size_t FrameGrabber::dropped() const {
  std::lock_guard<std::mutex> lock(mu_);
  return dropped_;
}

void FrameGrabber::StallUntil(double until_s) {
  std::lock_guard<std::mutex> lock(mu_);
  stall_until_ = until_s;
}

void FrameGrabber::Run() {
  double t0 = MonotonicS();
  int last_index = -1;
  for (;;) {
    FaultPoint("frame grabber");
    Grabbed g;
    if (sim_) {
      // Real time: the frame due now; wait (on the condition, so a stop wakes it) for the next.
      const double fps = sim_->Fps();
      int index = int(std::floor((MonotonicS() - t0) * fps));
      if (index <= last_index) {
        std::unique_lock<std::mutex> lock(mu_);
        const double due = t0 + (last_index + 1) / fps;
        cv_.wait_for(lock, std::chrono::duration<double>(std::max(0.0, due - MonotonicS())),
                     [&] { return stop_; });
        if (stop_) return;
        continue;
      }
      if (index >= sim_->FrameCount()) {
        if (!repeat_) break;
        t0 += sim_->FrameCount() / fps;  // the path again from its start
        last_index = -1;
        continue;
      }
      last_index = index;
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (stop_) return;
        if (MonotonicS() < stall_until_) continue;
      }
      g.frame.time_s = MonotonicS();
      sim_->Seek(index);
      FrameRead r = sim_->Read();
      if (r.status != FrameRead::Status::kFrame) break;
      g.frame.index = index;
      g.frame.image = std::move(r.image);
      g.truth = sim_->LastTruth();
    } else {
      FrameRead r = source_->Read();
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (stop_) return;
      }
      if (r.status == FrameRead::Status::kEnd) break;
      if (r.status == FrameRead::Status::kError) {
        std::lock_guard<std::mutex> lock(mu_);
        error_ = r.error;
        if (!source_->CanContinueAfterError()) break;
        continue;
      }
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (MonotonicS() < stall_until_) continue;
      }
      g.frame.index = r.index;
      // A camera's driver timestamp is CLOCK_MONOTONIC, like ours; a file has none.
      g.frame.time_s = r.timestamp_ms >= 0 && source_->Description().rfind("v4l2:", 0) == 0
                           ? r.timestamp_ms / 1000
                           : MonotonicS();
      g.frame.image = std::move(r.image);
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (slot_) ++dropped_;
      slot_ = std::move(g);
    }
    cv_.notify_all();
  }
  std::lock_guard<std::mutex> lock(mu_);
  ended_ = true;
  cv_.notify_all();
}

}  // namespace lintel::loop
