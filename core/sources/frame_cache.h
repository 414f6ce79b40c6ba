// Exact random access over any frame source: frame N is always the N-th decoded frame,
// however it was reached. Seekable sources (sim:, image folders) jump directly; a video is
// decoded forward and recent frames are kept in an LRU cache. A step back beyond the cache
// seeks by the frame's presentation time, recorded when it was first decoded (the decoder
// starts from the keyframe before it), and checks the timestamp of the frame it lands on;
// only if that does not match does it decode again from the first frame. A frame count from
// CAP_PROP_POS_FRAMES is never trusted: it lands off by a few frames for some codecs.
#pragma once

#include <list>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/sources/frame_source.h"

namespace lintel {

class FrameCache {
 public:
  static std::unique_ptr<FrameCache> Open(const std::string& spec, const SourceOptions& options,
                                          std::string* error, size_t capacity_frames = 160);
  // kFrame, kEnd (index past the end) or kError (decode failure at that frame).
  FrameRead Get(int index);
  // Frames in the source: the container's count for a video until decoding finds the true
  // end, then the true count. -1 when unknown.
  int FrameCount() const { return frame_count_; }
  std::string Description() const { return source_->Description(); }
  FrameSource& source() { return *source_; }
  int decoded_frames() const { return decoded_; }  // frames decoded so far (cost of seeking)
  int timestamp_seeks() const { return timestamp_seeks_; }  // backward jumps served by a seek
  int restarts() const { return restarts_; }  // backward jumps that decoded from the start

 private:
  FrameCache() = default;
  void Remember(int index, const FrameRead& read);

  std::string spec_;
  SourceOptions options_;
  std::unique_ptr<FrameSource> source_;
  size_t capacity_ = 160;
  int next_ = 0;  // index the source reads next
  int frame_count_ = -1;
  int decoded_ = 0, timestamp_seeks_ = 0, restarts_ = 0;
  std::vector<double> times_;  // presentation time (ms) of each frame decoded in order, or NaN
  bool SeekByTime(int index);
  int IndexOfTime(double ms) const;
  std::map<int, FrameRead> cache_;
  std::list<int> lru_;  // most recent first
};

}  // namespace lintel
