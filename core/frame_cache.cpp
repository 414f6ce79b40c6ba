#include "core/frame_cache.h"

#include <algorithm>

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

FrameRead FrameCache::Get(int index) {
  FrameRead end;
  end.index = index;
  if (index < 0 || (frame_count_ >= 0 && index >= frame_count_)) return end;
  if (auto it = cache_.find(index); it != cache_.end()) {
    lru_.remove(index);
    lru_.push_front(index);
    return it->second;
  }
  if (source_->CanSeek()) {
    source_->Seek(index);
    next_ = index;
  } else if (index < next_) {
    // Back past the cache: decode again from the first frame, the one exact starting point.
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
    if (r.status == FrameRead::Status::kError && !source_->CanContinueAfterError()) return r;
    // Keep the frames just before the target too: stepping back is the common move.
    if (r.index >= index - static_cast<int>(capacity_ / 2)) Remember(r.index, r);
    if (r.index == index) return r;
  }
}

}  // namespace lintel
