#include "app/gui/pipeline_worker.h"

#include "core/detect/result_json.h"
#include "core/sources/sim_source.h"

namespace lintel {

namespace {

constexpr int kOpenLane = 0, kFrameLane = 1;  // a source is opened before frames are read

// A result for `request`, before its frame is read: what it asked for and when.
std::shared_ptr<WorkResult> ResultFor(const WorkRequest& request) {
  auto out = std::make_shared<WorkResult>();
  out->serial = request.serial;
  out->frame = request.frame;
  out->params = request.params;
  out->requested = request.requested;
  if (request.pair) out->pair_serial = request.pair->serial;
  return out;
}

}  // namespace

PipelineWorker::PipelineWorker(std::function<void(std::shared_ptr<WorkResult>)> on_result,
                               std::function<void(OpenResult)> on_open)
    : on_result_(std::move(on_result)), on_open_(std::move(on_open)) {}

PipelineWorker::~PipelineWorker() = default;

void PipelineWorker::Open(const std::string& spec, const SourceOptions& options) {
  worker_.Drop(kFrameLane);  // requests were for the old source
  // An exception (a source that throws) becomes the open's error, shown in the bench's banner.
  worker_.Post(kOpenLane, {[this, spec, options](const JobControl&) { OpenNow(spec, options); },
                           {},
                           [this, spec](const std::string& message) {
                             OpenResult r;
                             r.spec = spec;
                             r.error = message;
                             on_open_(r);
                           }});
}

void PipelineWorker::Submit(const WorkRequest& request) {
  // The latest wins. An exception (a cv::Exception from a stage) becomes this request's error;
  // the worker goes on with the next request.
  worker_.Post(kFrameLane, {[this, request](const JobControl&) { ProcessNow(request); },
                            {},
                            [this, request](const std::string& message) {
                              auto out = ResultFor(request);
                              out->read.status = FrameRead::Status::kError;
                              out->read.error = message;
                              out->done = std::chrono::steady_clock::now();
                              on_result_(out);
                            }});
}

void PipelineWorker::Close() { Open("", {}); }

bool PipelineWorker::busy() const { return worker_.Busy(); }

void PipelineWorker::Verify(const cv::Mat& on, const cv::Mat& off, int key_frame,
                            const WorkRequest& request, WorkResult* out) {
  // The stripe and its walls depend only on the pair, the stripe parameters, the split
  // tolerance and the model: a detector slider does not redo them.
  const LaserKey key{key_frame, request.params.stripe, request.params.verify.split_tolerance,
                     *request.laser};
  if (!laser_cache_ || !(laser_key_ == key)) {
    laser_cache_ = AnalyseLaser(on, off, *request.laser, request.params);
    laser_key_ = key;
  }
  out->laser = laser_cache_;
  for (const cv::Rect2f& b : DoorBoxesInSource(out->result, {}))
    out->verifications.push_back(VerifyOpening(out->laser->range, out->laser->walls, b.x,
                                               b.x + b.width, request.params.verify,
                                               *request.laser));
}

void PipelineWorker::OpenNow(const std::string& spec, const SourceOptions& options) {
  OpenResult r;
  r.spec = spec;
  if (spec.empty()) {  // Close()
    frames_.reset();
    return;
  }
  auto frames = FrameCache::Open(spec, options, &r.error);
  if (frames) {
    frames_ = std::move(frames);
    sim_frame_ = -1;
    laser_cache_.reset();
    r.ok = true;
    r.description = frames_->Description();
    r.frame_count = frames_->FrameCount();
  }
  on_open_(r);
}

void PipelineWorker::ProcessNow(const WorkRequest& request) {
  auto out = ResultFor(request);
  if (request.pair) {
    // A laser pair from the rig: the off frame is searched, the pair verifies.
    const loop::LaserPair& pair = *request.pair;
    out->pair_serial = pair.serial;
    out->read.status = FrameRead::Status::kFrame;
    out->read.index = pair.off.index;
    out->read.image = pair.off.image;
    out->frame_count = frames_ ? frames_->FrameCount() : -1;
    out->camera = ToCameraFrame(pair.off.image, request.fit);
    out->result = DetectDoorways(out->camera.image, request.params);
    out->laser_on = pair.on.image;
    // A pair's key is its negative serial: never a frame number of the source.
    if (request.laser) Verify(pair.on.image, pair.off.image, -pair.serial, request, out.get());
  } else if (!frames_) {
    out->read.status = FrameRead::Status::kError;
    out->read.error = "no source open";
  } else {
    out->read = frames_->Get(request.frame);
    out->frame_count = frames_->FrameCount();
    if (out->read.status == FrameRead::Status::kFrame) {
      out->camera = ToCameraFrame(out->read.image, request.fit);
      out->result = DetectDoorways(out->camera.image, request.params);
      if (auto* sim = dynamic_cast<SimSource*>(&frames_->source())) {
        // A sim frame's truth and laser-on exposure depend on the frame alone: render them
        // once per frame, not again on every slider move.
        // With the simulated devices attached the pose may have changed since: render again.
        if (sim_frame_ != request.frame || sim->FramesDependOnDevices()) {
          sim_frame_ = request.frame;
          sim_laser_on_.release();
          if (sim->LastTruth().frame == request.frame)
            sim_truth_ = sim->LastTruth();
          else
            sim->RenderFrame(request.frame, false, &sim_truth_);  // it came from the cache
        }
        out->truth = sim_truth_;
        if (request.laser) {  // the laser-on exposure of the same pose, then verify
          if (sim_laser_on_.empty()) sim_laser_on_ = sim->RenderFrame(request.frame, true, nullptr);
          out->laser_on = sim_laser_on_;
          Verify(out->laser_on, out->read.image, request.frame, request, out.get());
        }
      }
    }
  }
  out->done = std::chrono::steady_clock::now();
  on_result_(out);
}

}  // namespace lintel
