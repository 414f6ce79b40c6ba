// The bench's frame requests to its worker and their timings: each request gets a serial, the
// newest result is the one shown (an older answer overtaken by a newer request is dropped),
// and the time from a request to every pane painting its result (what a user sees after a
// slider step) and between shown results (the frame rate) are kept for the Timing table.
// No window: MainWindow asks it and tells it what happened.
#pragma once

#include <QElapsedTimer>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/pipeline_worker.h"

namespace lintel {

class FrameRequests {
 public:
  // The serial of a new request, awaited from now on.
  uint64_t Issue();
  // Whether `r` answers a request older than the result shown.
  bool Overtaken(const WorkResult& r) const;
  // `r` is shown at `now`; `counted`: a frame was read (an unreadable one counts no interval).
  void Shown(std::shared_ptr<WorkResult> r, SteadyTime now, bool counted = true);
  // Every pane painted `serial` at `now`: its latency from the request, counted once per result;
  // nullopt when it is not the result shown or was counted already.
  std::optional<double> Painted(uint64_t serial, SteadyTime now);
  // The last request's result is the one shown.
  bool Settled() const { return shown_ && shown_->serial == awaited_; }

  const std::shared_ptr<WorkResult>& shown() const { return shown_; }
  double last_latency_ms() const { return last_latency_ms_; }
  double MedianLatencyMs() const;   // of the last 50
  double ShownWorkMs() const;       // the shown result: its request to its result, ms (0: none)
  double MedianIntervalMs() const;  // between the last 31 shown results
  QElapsedTimer& table_changed() { return table_changed_; }  // since the Timing table changed

 private:
  uint64_t next_ = 1, awaited_ = 0, reported_ = 0;
  std::shared_ptr<WorkResult> shown_;
  double last_latency_ms_ = 0;
  std::vector<double> latencies_, intervals_;
  SteadyTime last_shown_{};
  QElapsedTimer table_changed_;
};

}  // namespace lintel
