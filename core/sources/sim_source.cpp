#include "core/sources/sim_source.h"

#include <cmath>

#include "core/sim/calibration_target.h"
#include "core/sim/scene_json.h"
#include "core/sim/world.h"

namespace lintel {

SimSource::SimSource(sim::Scene scene, const SourceOptions& options)
    : scene_(std::move(scene)), options_(options) {
  if (options_.sim_seed) scene_.seed = options_.sim_seed;
  if (options_.sim_speed > 0) scene_.path.speed = options_.sim_speed;
  description_ = "sim:" + scene_.name;
  renderer_ = std::make_unique<sim::Renderer>(sim::BuildWorld(scene_));
  const double seconds =
      (scene_.path.end - scene_.path.start) / scene_.path.speed + scene_.path.hold_s;
  frame_count_ = static_cast<int>(std::floor(seconds * scene_.camera.fps)) + 1;
}

bool SimSource::LaserFor(int index) const {
  switch (options_.sim_laser) {
    case SimLaser::kOff:
      return false;
    case SimLaser::kOn:
      return true;
    case SimLaser::kAlternate:
      return index % 2 == 1;
  }
  return false;
}

cv::Mat SimSource::RenderFrame(int index, bool laser_on, double pan_deg, double tilt_deg,
                               sim::FrameTruth* truth) {
  sim::RenderRequest req;
  req.frame = index;
  req.chair = sim::ChairAt(scene_, index / scene_.camera.fps);
  req.rig.pan_deg = pan_deg;
  req.rig.tilt_deg = tilt_deg;
  req.rig.laser_on = laser_on;
  req.pose = sim::MakeCameraPose(scene_.rig, req.chair, req.rig);
  return renderer_->Render(req, truth);
}

cv::Mat SimSource::RenderFrame(int index, bool laser_on, sim::FrameTruth* truth) {
  sim::RenderRequest req;
  req.frame = index;
  req.chair = sim::ChairAt(scene_, index / scene_.camera.fps);
  req.rig.pan_deg = scene_.rig.pan_deg;
  req.rig.tilt_deg = scene_.rig.tilt_deg;
  req.rig.laser_on = laser_on;
  if (link_) {
    const sim::LinkRig r = link_->Rig();
    req.rig.pan_deg = r.pan_deg;
    req.rig.tilt_deg = r.tilt_deg;
    req.rig.laser_on = r.LaserLitAt(sim::SteadyNowS());
    req.pan_rate_deg_s = r.pan_rate_deg_s;
    link_->PublishChair({req.chair.x, req.chair.z, req.chair.yaw_deg, req.chair.time_s, index});
  }
  req.pose = sim::MakeCameraPose(scene_.rig, req.chair, req.rig);
  return renderer_->Render(req, truth);
}

FrameRead SimSource::Read() {
  FrameRead r;
  r.index = next_;
  if (next_ >= frame_count_) return r;
  r.image = RenderFrame(next_, LaserFor(next_), &truth_);
  r.status = FrameRead::Status::kFrame;
  ++next_;
  return r;
}

bool SimSource::AttachLink(const std::string& dir, std::string* error) {
  link_ = sim::Link::Open(dir, false, error);
  return link_ != nullptr;
}

bool SimSource::Seek(int index) {
  if (index < 0 || index >= frame_count_) return false;
  next_ = index;
  return true;
}

std::unique_ptr<SimSource> OpenSimSource(const std::string& spec, const SourceOptions& options,
                                         std::string* error) {
  const std::string name = spec.rfind("sim:", 0) == 0 ? spec.substr(4) : spec;
  // The calibration target (not a corridor, so not among the built-in scenes): at 2 m when
  // opened as a source; `calibrate --capture` and the Calibration page place it at the typed
  // distance.
  sim::SceneLoad load = name == "calibration" ? sim::SceneLoad{sim::CalibrationTargetScene(2.0), {}}
                                              : sim::ResolveScene(name);
  if (!load.scene) {
    *error = load.errors.empty() ? "sim:" + name + ": cannot load scene" : load.errors.front();
    for (size_t i = 1; i < load.errors.size(); ++i) *error += "\n" + load.errors[i];
    return nullptr;
  }
  auto source = std::make_unique<SimSource>(*load.scene, options);
  if (!options.sim_link.empty() && !source->AttachLink(options.sim_link, error)) return nullptr;
  return source;
}

}  // namespace lintel
