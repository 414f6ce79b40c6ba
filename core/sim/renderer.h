// Renders 640x480 BGR frames of a World: a z-buffered quad rasteriser, procedural textures,
// ceiling lights with a specular floor, glass, the red laser stripe, then the sensor: optics
// blur, radial distortion, motion blur, noise and optional JPEG. Deterministic per seed and
// frame; single-threaded.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "core/sim/camera.h"
#include "core/sim/truth.h"
#include "core/sim/world.h"

namespace lintel::sim {

struct RenderRequest {
  CameraPose pose;
  ChairPose chair;
  RigState rig;
  int frame = 0;              // seeds the sensor noise
  double pan_rate_deg_s = 0;  // servo motion during the exposure (motion blur)
};

class Renderer {
 public:
  explicit Renderer(const World& world);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The frame; fills *truth when given.
  cv::Mat Render(const RenderRequest& request, FrameTruth* truth = nullptr);
  const Intrinsics& intrinsics() const;
  const World& world() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lintel::sim
