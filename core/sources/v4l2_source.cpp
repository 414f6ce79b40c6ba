// A V4L2 camera as a frame source. A stall, a corrupt frame or an unplug is a kError read
// that says what happened; the next read tries to recover, so the caller keeps running.
#include <memory>

#include "core/camera/v4l2_camera.h"
#include "core/sources/frame_source.h"

namespace lintel {
namespace {

constexpr int kFrameTimeoutMs = 2000;  // a camera silent this long is stalled

class V4l2Source : public FrameSource {
 public:
  V4l2Source(std::unique_ptr<camera::V4l2Camera> cam, const camera::CameraChoice& choice)
      : cam_(std::move(cam)), choice_(choice) {}
  // The exposure, white balance and gain the laser pairs needed locked go back to what they
  // were when the camera was opened.
  ~V4l2Source() override { cam_->RestoreExposure(); }
  std::string Description() const override {
    return "v4l2:" + cam_->path() + " (" + cam_->info().card + ", " + cam_->format().Text() + ")";
  }
  bool CanContinueAfterError() const override { return true; }

  FrameRead Read() override {
    FrameRead r;
    if (!cam_->streaming()) {
      if (!cam_->Recover()) {
        r.status = FrameRead::Status::kError;
        r.error = "camera unavailable, retrying: " + cam_->error();
        return r;
      }
      Configure(nullptr);
    }
    camera::Grab g = cam_->Read(kFrameTimeoutMs);
    r.index = index_;
    if (g.status == camera::GrabStatus::kFrame) {
      r.status = FrameRead::Status::kFrame;
      r.image = std::move(g.image);
      r.timestamp_ms = g.timestamp_ms;
      r.index = index_++;
      return r;
    }
    r.status = FrameRead::Status::kError;
    r.error = g.message;
    if (g.status == camera::GrabStatus::kStreamError ||
        g.status == camera::GrabStatus::kDisconnected) {
      cam_->Close();  // the next Read recovers (reopening by bus address)
    }
    return r;
  }

  // Exposure lock and the saved controls, on open and again after every recovery.
  void Configure(std::vector<std::string>* messages) {
    if (choice_.lock_exposure) {
      for (auto& line : cam_->LockExposure())
        if (messages) messages->push_back(cam_->path() + ": " + line);
    }
    if (!choice_.controls.empty()) {
      const auto report = cam_->ApplySettings(choice_.controls);
      if (messages)
        for (const auto& m : report.messages) messages->push_back(m);
    }
    if (messages && !cam_->format().adjusted.empty())
      messages->push_back(cam_->path() + ": " + cam_->format().adjusted);
  }

 private:
  std::unique_ptr<camera::V4l2Camera> cam_;
  camera::CameraChoice choice_;
  int index_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> OpenV4l2Source(const std::string& path, const SourceOptions& options,
                                            std::string* error) {
  camera::CaptureRequest req;
  req.fps = options.camera.fps;
  req.formats = options.camera.format == "MJPG" ? std::vector{camera::kMjpeg, camera::kYuyv}
                                                : std::vector{camera::kYuyv, camera::kMjpeg};
  std::string device = path;
  if (device.rfind("bus:", 0) == 0) {  // remembered by bus address: find its node now
    const std::string bus = device.substr(4);
    device.clear();
    for (const auto& d : camera::ListCameras())
      if (d.bus_info == bus) device = d.path;
    if (device.empty()) {
      *error = "no camera at bus address " + bus + " is plugged in";
      return nullptr;
    }
  }
  auto cam = std::make_unique<camera::V4l2Camera>();
  if (!cam->Open(device, req)) {
    *error = cam->error();
    return nullptr;
  }
  auto source = std::make_unique<V4l2Source>(std::move(cam), options.camera);
  source->Configure(options.camera_messages);
  return source;
}

}  // namespace lintel
