// The chair in simulated time: the synthetic world rendered frame by frame, the simulated
// controller and glove (core/sim, what the firmware must do) on serial lines in memory, the
// host's real Controller and Glove, and the runner's own LoopHost, ticked every 5 ms as the
// runner ticks. No clock, no ptys, no threads: a run is the same every time, and a fault can
// be put at any tick (bytes either way, an unplugged cable, a stalled camera, a dead laser
// driver, a frozen host or controller).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/devices/controller.h"
#include "core/devices/glove.h"
#include "core/loop/loop_host.h"
#include "core/params/params.h"
#include "core/sim/controller_sim.h"
#include "core/simlab/loop_score.h"
#include "core/sources/sim_source.h"

namespace lintel::testing {

// A serial line in memory, one direction each way; closing it fails the host's writes.
class MemoryLine : public devices::Transport {
 public:
  bool Write(std::span<const uint8_t> bytes) override;
  std::vector<uint8_t> Read(int timeout_ms) override;
  bool IsOpen() const override { return open; }
  std::string error() const override { return open ? "" : "unplugged"; }
  std::vector<uint8_t> to_device, to_host;
  bool open = true;
};

// Rendered frames shared by runs of one scene that start alike (a sweep repeats the same first
// seconds many times): keyed by frame, laser light and the pan/tilt unit's exact position.
class FrameCache {
 public:
  const cv::Mat* Find(int index, bool lit, double pan, double tilt, sim::FrameTruth* truth) const;
  void Add(int index, bool lit, double pan, double tilt, const cv::Mat& image,
           const sim::FrameTruth& truth);

 private:
  using Key = std::tuple<int, bool, double, double>;
  std::map<Key, std::pair<cv::Mat, sim::FrameTruth>> frames_;
};

class SimTimeRig {
 public:
  static constexpr double kTickS = 0.005;  // the runner's tick
  explicit SimTimeRig(const std::string& scene, const DetectorParams& params = {},
                      const devices::SafetyLimits& limits = {}, FrameCache* cache = nullptr);

  void Tick();  // 5 ms: the devices, the camera, the host
  void Run(double seconds);
  bool done() const { return index_ >= sim_->FrameCount(); }
  double now() const { return now_; }
  double start() const { return start_s_; }

  // Faults.
  void InjectTowardsHost(const std::vector<uint8_t>& bytes);        // as from the controller
  void InjectTowardsController(const std::vector<uint8_t>& bytes);  // as from the host
  void Unplug();  // the controller's cable: the host's link fails, the controller loses its host
  void Replug();
  void StallCameraUntil(double t) { camera_stalled_until_ = t, faulted_ = true; }
  void FreezeHostUntil(double t) { host_frozen_until_ = t, faulted_ = true; }
  void FreezeControllerUntil(double t) { controller_frozen_until_ = t, faulted_ = true; }
  // The laser lights, the controller reports it, and the camera sees no stripe until t.
  void HideStripeUntil(double t) { stripe_hidden_until_ = t, faulted_ = true; }
  void SetLaserDead(bool dead) { controller_sim_.set_laser_dead(dead, now_), faulted_ = true; }

  // What happened.
  const std::vector<loop::LoopEvent>& events() const { return events_; }
  const std::vector<loop::GloveNews>& told() const { return told_; }
  // What the host's speaker (host().SetSpeaker) reported: begun, finished, cut, dropped.
  const std::vector<speech::SpeechReport>& spoken() const { return spoken_; }
  int glove_packets() const { return glove_patterns_; }  // what reached the simulated glove
  // The laser's light as the simulated controller gave it (closed at now for one still lit).
  std::vector<std::pair<double, double>> LitSpans() const;
  double LongestLitS() const;
  // The largest share of any window_s the laser was lit.
  double LitDutyMax(double window_s) const;
  // Frames that arrived at the host, and the longest time frames kept arriving while the loop
  // neither searched one nor produced an event (blind), in seconds.
  int frames_delivered() const { return frames_delivered_; }
  double LongestBlindS() const { return longest_blind_s_; }
  const sim::ControllerSim& controller_sim() const { return controller_sim_; }
  devices::Controller& controller() { return *controller_; }
  loop::LoopHost& host() { return *host_; }
  LoopScore Score() const { return scorer_.Finish(); }
  // The laser off at the end and confirmed, as the runner finishes.
  bool Finish();

 private:
  std::optional<loop::CameraFrame> Camera();
  void AdvanceController();

  DetectorParams params_;
  std::unique_ptr<SimSource> sim_;
  sim::World world_;
  sim::ControllerSim controller_sim_;
  protocol::GloveDecoder glove_sim_;
  MemoryLine* controller_line_ = nullptr;
  MemoryLine* glove_line_ = nullptr;
  bool plugged_ = true;
  std::unique_ptr<devices::Controller> controller_;
  std::unique_ptr<devices::Glove> glove_;
  std::unique_ptr<loop::LoopHost> host_;
  LoopScorer scorer_;
  FrameCache* cache_;
  bool faulted_ = false;  // from the first fault on, frames are this run's own: not cached
  double start_s_ = 100, now_ = 100;
  int index_ = 0;
  double next_frame_s_ = 100;
  double stripe_hidden_until_ = -1;
  double camera_stalled_until_ = -1, host_frozen_until_ = -1, controller_frozen_until_ = -1;
  std::optional<loop::CameraFrame> waiting_;  // the grabber's one-slot mailbox
  std::vector<loop::LoopEvent> events_;
  std::vector<loop::GloveNews> told_;
  std::vector<speech::SpeechReport> spoken_;
  int glove_patterns_ = 0;
  int frames_delivered_ = 0, searched_seen_ = 0;
  double last_activity_s_ = 100, last_frame_s_ = 100, longest_blind_s_ = 0;
};

}  // namespace lintel::testing
