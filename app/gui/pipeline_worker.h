// The GUI's processing thread (a BackgroundWorker with two lanes: opening a source, then frame
// requests). Opening a source and running the pipeline happen here, never on the UI thread.
// Requests coalesce: while one frame is processed, newer requests replace older ones, so the
// latest slider position always wins and nothing queues up.
#pragma once

#include <chrono>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/detect/pipeline.h"
#include "core/laser/laser_frame.h"
#include "core/params/params.h"
#include "core/rig/pair_taker.h"
#include "core/sim/truth.h"
#include "core/sources/camera_frame.h"
#include "core/sources/frame_cache.h"
#include "core/util/background_worker.h"

namespace lintel {

using SteadyTime = std::chrono::steady_clock::time_point;

struct WorkRequest {
  uint64_t serial = 0;
  int frame = 0;
  DetectorParams params;
  FrameFit fit = FrameFit::kFit;
  std::optional<LaserModel> laser;  // verify with the laser (sim: sources, laser pairs)
  // A laser pair from the rig (laser pairs mode): analysed instead of the source's frame.
  std::shared_ptr<const loop::LaserPair> pair;
  SteadyTime requested{};
};

struct WorkResult {
  uint64_t serial = 0;
  int frame = 0;
  int frame_count = -1;
  FrameRead read;  // kFrame, or kEnd / kError with a message
  CameraFrame camera;
  FrameResult result;
  DetectorParams params;
  std::optional<sim::FrameTruth> truth;  // sim: sources
  // sim: sources with a laser model: the laser-on frame of the same pose, its range profile
  // and each candidate's verification (in candidate order).
  std::optional<LaserFrame> laser;
  cv::Mat laser_on;
  std::vector<Verification> verifications;
  int pair_serial = 0;  // the rig's laser pair analysed (0: the source's frame)
  SteadyTime requested{}, done{};
};

struct OpenResult {
  bool ok = false;
  std::string spec, description, error;
  int frame_count = -1;
};

class PipelineWorker {
 public:
  // Callbacks run on the worker thread; the GUI re-posts them to its own thread.
  PipelineWorker(std::function<void(std::shared_ptr<WorkResult>)> on_result,
                 std::function<void(OpenResult)> on_open);
  ~PipelineWorker();
  void Open(const std::string& spec, const SourceOptions& options);
  void Submit(const WorkRequest& request);
  void Close();  // lets the source go (a camera the rig needs); results say "no source open"
  bool busy() const;

 private:
  // Jobs of the worker thread: open a source (or let it go), then one frame request.
  void OpenNow(const std::string& spec, const SourceOptions& options);
  void ProcessNow(const WorkRequest& request);
  // Stripe, range and walls of a laser pair (cached by key_frame and the laser parameters),
  // then every candidate's verification, into *out.
  void Verify(const cv::Mat& on, const cv::Mat& off, int key_frame, const WorkRequest& request,
              WorkResult* out);
  std::function<void(std::shared_ptr<WorkResult>)> on_result_;
  std::function<void(OpenResult)> on_open_;
  std::unique_ptr<FrameCache> frames_;  // worker thread only
  int sim_frame_ = -1;                  // the sim frame sim_truth_ and sim_laser_on_ belong to
  sim::FrameTruth sim_truth_;
  cv::Mat sim_laser_on_;
  struct LaserKey {
    int frame = -1;
    StripeParams stripe;
    double split_tolerance = 0;
    LaserModel model;
    bool operator==(const LaserKey& o) const {
      auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; };
      return frame == o.frame && same(stripe, o.stripe) && split_tolerance == o.split_tolerance &&
             same(model, o.model);
    }
  };
  LaserKey laser_key_;
  std::optional<LaserFrame> laser_cache_;
  BackgroundWorker worker_{"pipeline worker", 2};  // last: joined before the rest goes
};

}  // namespace lintel
