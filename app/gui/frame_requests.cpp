#include "app/gui/frame_requests.h"

#include <algorithm>

namespace lintel {
namespace {

double Ms(SteadyTime a, SteadyTime b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

uint64_t FrameRequests::Issue() {
  awaited_ = next_++;
  return awaited_;
}

bool FrameRequests::Overtaken(const WorkResult& r) const {
  return r.serial < (shown_ ? shown_->serial : 0);
}

void FrameRequests::Shown(std::shared_ptr<WorkResult> r, SteadyTime now, bool counted) {
  if (counted) {
    if (last_shown_ != SteadyTime{}) {
      intervals_.push_back(Ms(last_shown_, now));
      if (intervals_.size() > 30) intervals_.erase(intervals_.begin());
    }
    last_shown_ = now;
  }
  shown_ = std::move(r);
}

std::optional<double> FrameRequests::Painted(uint64_t serial, SteadyTime now) {
  if (!shown_ || serial != shown_->serial || reported_ == serial) return std::nullopt;
  reported_ = serial;
  last_latency_ms_ = Ms(shown_->requested, now);
  latencies_.push_back(last_latency_ms_);
  if (latencies_.size() > 50) latencies_.erase(latencies_.begin());
  return last_latency_ms_;
}

double FrameRequests::MedianLatencyMs() const { return Median(latencies_); }
double FrameRequests::ShownWorkMs() const {
  return shown_ ? Ms(shown_->requested, shown_->done) : 0;
}
double FrameRequests::MedianIntervalMs() const { return Median(intervals_); }

}  // namespace lintel
