#include "core/sources/frame_cache.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace lintel {

std::unique_ptr<FrameCache> FrameCache::Open(const std::string& spec, const SourceOptions& options,
                                             std::string* error, size_t capacity_frames) {
  std::unique_ptr<FrameCache> c(new FrameCache());
  c->source_ = OpenFrameSource(spec, error, options);
  if (!c->source_) return nullptr;
  c->spec_ = spec;
  c->options_ = options;
  c->capacity_ = std::max<size_t>(2, capacity_frames);
  c->frame_count_ = c->source_->FrameCount();
  return c;
}

void FrameCache::Remember(int index, const FrameRead& read) {
  if (cache_.count(index)) {
    lru_.remove(index);
  } else if (cache_.size() >= capacity_) {
    cache_.erase(lru_.back());
    lru_.pop_back();
  }
  cache_[index] = read;
  lru_.push_front(index);
}

int FrameCache::IndexOfTime(double ms) const {
  // The recorded frame whose time is closest, if within a quarter of the frame interval.
  int best = -1;
  double best_d = 1e18;
  for (size_t i = 0; i < times_.size(); ++i) {
    if (std::isnan(times_[i])) continue;
    const double d = std::abs(times_[i] - ms);
    if (d < best_d) best_d = d, best = int(i);
  }
  if (best < 0) return -1;
  double interval = 1e18;
  for (int n : {best - 1, best + 1})
    if (n >= 0 && n < int(times_.size()) && !std::isnan(times_[size_t(n)]))
      interval = std::min(interval, std::abs(times_[size_t(n)] - times_[size_t(best)]));
  return best_d <= 0.25 * interval ? best : -1;
}

bool FrameCache::SeekByTime(int index) {
  if (size_t(index) >= times_.size() || std::isnan(times_[size_t(index)])) return false;
  if (!source_->SeekTime(times_[size_t(index)])) return false;
  // Read one frame and name it by its timestamp; the loop in Get() then goes on from there.
  FrameRead r = source_->Read();
  ++decoded_;
  const int landed = r.status == FrameRead::Status::kFrame ? IndexOfTime(r.timestamp_ms) : -1;
  if (landed < 0 || landed > index) {
    // Landed somewhere we cannot name, or past the frame: start over from the beginning.
    ++restarts_;
    std::string error;
    auto again = OpenFrameSource(spec_, &error, options_);
    if (again) source_ = std::move(again);
    next_ = 0;
    return false;
  }
  r.index = landed;
  Remember(landed, r);
  next_ = landed + 1;
  return true;
}

FrameRead FrameCache::Get(int index) {
  FrameRead end;
  end.index = index;
  if (index < 0 || (frame_count_ >= 0 && index >= frame_count_)) return end;
  if (source_->FramesDependOnDevices() && source_->Seek(index)) {
    // A frame of the devices' pose now, whatever was rendered before: never from the cache.
    ++decoded_;
    next_ = index + 1;
    return source_->Read();
  }
  if (auto it = cache_.find(index); it != cache_.end()) {
    lru_.remove(index);
    lru_.push_front(index);
    return it->second;
  }
  auto cached = [&]() -> std::optional<FrameRead> {
    if (auto it = cache_.find(index); it != cache_.end()) return it->second;
    return std::nullopt;
  };
  if (source_->CanSeek()) {
    source_->Seek(index);
    next_ = index;
  } else if (index < next_ && SeekByTime(index)) {
    ++timestamp_seeks_;
    if (auto hit = cached()) return *hit;  // landed exactly on it
  } else if (index < next_) {
    // Back past the cache with no usable timestamp: decode again from the first frame, the
    // one starting point that is always exact.
    ++restarts_;
    std::string error;
    auto again = OpenFrameSource(spec_, &error, options_);
    if (!again) {
      FrameRead r;
      r.index = index;
      r.status = FrameRead::Status::kError;
      r.error = error;
      return r;
    }
    source_ = std::move(again);
    next_ = 0;
  }
  for (;;) {
    FrameRead r = source_->Read();
    ++decoded_;
    if (r.status == FrameRead::Status::kEnd) {
      frame_count_ = next_;  // the true length
      end.index = index;
      return end;
    }
    r.index = next_++;
    if (r.status == FrameRead::Status::kFrame && !source_->CanSeek()) {
      // Remember when each frame is presented, for seeking back to it later; a timestamp
      // that does not increase is not one.
      if (times_.size() <= size_t(r.index)) times_.resize(size_t(r.index) + 1, std::nan(""));
      const bool increasing = r.index == 0 || std::isnan(times_[size_t(r.index) - 1]) ||
                              r.timestamp_ms > times_[size_t(r.index) - 1];
      times_[size_t(r.index)] = r.timestamp_ms >= 0 && increasing ? r.timestamp_ms : std::nan("");
    }
    if (r.status == FrameRead::Status::kError && !source_->CanContinueAfterError()) return r;
    // Keep the frames just before the target too: stepping back is the common move.
    if (r.index >= index - static_cast<int>(capacity_ / 2)) Remember(r.index, r);
    if (r.index == index) return r;
  }
}

}  // namespace lintel
