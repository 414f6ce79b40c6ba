// `sim:SCENE`: frames rendered from the synthetic world, with ground truth for each frame.
// Frame N is rendered from the chair's pose at N / fps seconds, so any frame can be reached
// directly and identically; with a device link, pan/tilt and laser come from the simulated
// controller instead of the scene file.
#pragma once

#include <memory>
#include <string>

#include "core/sim/link.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sources/frame_source.h"

namespace lintel {

class SimSource : public FrameSource {
 public:
  SimSource(sim::Scene scene, const SourceOptions& options);
  std::string Description() const override { return description_; }
  FrameRead Read() override;
  int FrameCount() const override { return frame_count_; }
  bool CanSeek() const override { return true; }
  bool Seek(int index) override;
  bool FramesDependOnDevices() const override { return link_ != nullptr; }

  // Renders frame `index` with the given laser state (the verification stage grabs laser-on
  // and laser-off frames of the same pose this way).
  cv::Mat RenderFrame(int index, bool laser_on, sim::FrameTruth* truth);
  // The same pose with the pan/tilt unit turned (degrees, left and up positive), as the
  // verification step does to centre a candidate.
  cv::Mat RenderFrame(int index, bool laser_on, double pan_deg, double tilt_deg,
                      sim::FrameTruth* truth);
  // Takes pan/tilt/laser from the device simulator's link in `dir` from now on.
  bool AttachLink(const std::string& dir, std::string* error);
  // Ground truth of the frame the last Read() returned.
  const sim::FrameTruth& LastTruth() const { return truth_; }
  const sim::Scene& scene() const { return scene_; }
  const sim::Renderer& renderer() const { return *renderer_; }
  double Fps() const { return scene_.camera.fps; }

 private:
  bool LaserFor(int index) const;

  sim::Scene scene_;
  SourceOptions options_;
  std::string description_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<sim::Link> link_;
  int frame_count_ = 0;
  int next_ = 0;
  sim::FrameTruth truth_;
};

// Opens "sim:NAME" (a built-in scene or a scene file path); nullptr with *error.
std::unique_ptr<SimSource> OpenSimSource(const std::string& spec, const SourceOptions& options,
                                         std::string* error);

}  // namespace lintel
