// Candidates followed across frames: each detection continues the track it overlaps most
// (IoU at least loop.track_iou), or starts a new one; a track unseen for more than
// loop.track_max_missed frames ends. Boxes are smoothed so a jittering candidate keeps
// one identity and a steady position.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/params/params.h"

namespace lintel::loop {

struct Track {
  int id = 0;
  cv::Rect2f box;   // smoothed, frame pixels
  cv::Rect2f seen;  // as last detected (the box in the frame it was last seen in)
  int hits = 0;     // frames it was detected in
  float score = 0;  // the detections' candidate scores, smoothed like the box
  int missed = 0;   // frames since it was last detected
  double first_s = 0, last_s = 0;
  // The loop's bookkeeping: when it was last verified or failed, and how.
  double last_try_s = -1e9;
  bool verified = false;
  int failures = 0;  // verifications that failed in a row (each doubles the wait)
  // The last one was a weak measurement at this distance (m; 0 if none): far off, or too
  // few laser returns. Worth measuring again once the chair is nearer.
  double weak_m = 0;
  int doorway = -1;  // the remembered doorway it was matched to (-1 none)
};

class Tracker {
 public:
  // Updates with one frame's detections (frame pixels) and their candidate scores (may be
  // empty); returns the live tracks.
  const std::vector<Track>& Update(const std::vector<cv::Rect2f>& boxes, double time_s,
                                   const LoopParams& params, const std::vector<float>& scores = {});
  const std::vector<Track>& tracks() const { return tracks_; }
  std::vector<Track>& mutable_tracks() { return tracks_; }  // the loop keeps its notes in them
  Track* Find(int id);

 private:
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

float IoU(const cv::Rect2f& a, const cv::Rect2f& b);

// How established a track is, in [0, 1]: its hits against loop.persist_frames.
float Persistence(const Track& track, const LoopParams& params);
// A tracked candidate's confidence: its smoothed score times its persistence.
float Confidence(const Track& track, const LoopParams& params);

}  // namespace lintel::loop
