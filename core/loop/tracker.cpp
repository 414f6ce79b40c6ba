#include "core/loop/tracker.h"

#include <algorithm>

namespace lintel::loop {

float IoU(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  const float uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.f;
}

Track* Tracker::Find(int id) {
  for (auto& t : tracks_)
    if (t.id == id) return &t;
  return nullptr;
}

float Persistence(const Track& t, const LoopParams& p) {
  return std::min(1.f,
                  static_cast<float>(t.hits) / static_cast<float>(std::max(1, p.persist_frames)));
}

float Confidence(const Track& t, const LoopParams& p) { return t.score * Persistence(t, p); }

const std::vector<Track>& Tracker::Update(const std::vector<cv::Rect2f>& boxes, double time_s,
                                          const LoopParams& params,
                                          const std::vector<float>& scores) {
  auto score_of = [&](size_t b) { return b < scores.size() ? scores[b] : 0.f; };
  // Greedy association, best overlap first: simple and stable for the few candidates a
  // corridor frame has.
  struct Pair {
    float iou;
    size_t track, box;
  };
  std::vector<Pair> pairs;
  for (size_t t = 0; t < tracks_.size(); ++t)
    for (size_t b = 0; b < boxes.size(); ++b) {
      const float iou = IoU(tracks_[t].box, boxes[b]);
      if (iou >= params.track_iou) pairs.push_back({iou, t, b});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
  std::vector<bool> track_used(tracks_.size()), box_used(boxes.size());
  const float a = float(params.smoothing);
  for (const Pair& p : pairs) {
    if (track_used[p.track] || box_used[p.box]) continue;
    track_used[p.track] = box_used[p.box] = true;
    Track& t = tracks_[p.track];
    const cv::Rect2f& n = boxes[p.box];
    t.box = cv::Rect2f(a * t.box.x + (1 - a) * n.x, a * t.box.y + (1 - a) * n.y,
                       a * t.box.width + (1 - a) * n.width, a * t.box.height + (1 - a) * n.height);
    t.seen = n;
    t.score = a * t.score + (1 - a) * score_of(p.box);
    ++t.hits;
    t.missed = 0;
    t.last_s = time_s;
  }
  for (size_t t = 0; t < tracks_.size(); ++t)
    if (!track_used[t]) ++tracks_[t].missed;
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return t.missed > params.track_max_missed; }),
                tracks_.end());
  for (size_t b = 0; b < boxes.size(); ++b) {
    if (box_used[b]) continue;
    Track t;
    t.id = next_id_++;
    t.box = t.seen = boxes[b];
    t.score = score_of(b);
    t.hits = 1;
    t.first_s = t.last_s = time_s;
    tracks_.push_back(t);
  }
  return tracks_;
}

}  // namespace lintel::loop
