// The closed loop that runs on the chair (the thesis's Figure 3.1) as a pure state machine:
// camera frames and the devices' state go in, commands (laser, glove) and events come out.
// No I/O and no clock of its own, so a recorded session replays to the same decisions.
//
//   Search  - candidate search on every laser-off frame; candidates tracked; one that has
//             persisted loop.persist_frames is verified (if the laser's duty cycle allows).
//   Verify  - laser on; when the controller reports it on and loop.settle_ms has passed, the
//             next frame is the laser-on frame and the last laser-off frame its pair; laser
//             off; range; verify.
//   Notify  - a verified doorway within loop.announce_max_m is announced on the glove (its
//             direction and distance), once per approach and again only when its direction or
//             distance class changes. A candidate that failed is never announced.
//   Safe    - a stalled camera, a lost or silent controller: laser off, say why, wait, resume.
#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/laser/laser_frame.h"
#include "core/loop/doorway_memory.h"
#include "core/loop/tracker.h"
#include "core/params.h"
#include "core/protocol/glove_protocol.h"

namespace lintel::loop {

enum class LoopState { kSearch, kVerify, kSafe };
const char* StateName(LoopState s);

struct DeviceView {
  bool controller_ok = false;
  bool glove_ok = false;
  std::optional<bool> laser_on;  // as the controller last reported it
  double last_report_s = -1e9;   // when the controller last reported anything
  int pan = 180;                 // protocol degrees, as reported (180 ahead)
  bool operator==(const DeviceView&) const = default;
};

struct CameraFrame {
  double time_s = 0;  // capture time
  int index = 0;
  cv::Mat image;      // BGR, 640x480
};

struct StepInput {
  double now_s = 0;
  std::optional<CameraFrame> frame;
  DeviceView devices;
};

struct Command {
  enum class Kind { kLaser, kGlove } kind = Kind::kLaser;
  bool laser_on = false;
  protocol::GlovePattern pattern;
};

struct Announcement {
  int doorway = 0;
  double time_s = 0;
  double distance_m = 0, bearing_deg = 0, width_m = 0;  // chair frame, bearing + left
  devices::Direction direction = devices::Direction::kAhead;
  std::string distance_class;
  int trigger_frame = 0;      // the frame whose candidate was verified
  double trigger_time_s = 0;  // its capture time: the latency runs from here
  std::string Text() const;   // "doorway on the left (ahead-left), 2.4 m, 0.91 m wide"
};

// Everything the loop decided: state changes, verifications, announcements, faults.
struct LoopEvent {
  double time_s = 0;
  std::string kind;  // state, verify, announce, fault, skip
  nlohmann::json data;
  nlohmann::json ToJson() const;
};

struct StepOutput {
  std::vector<Command> commands;
  std::vector<LoopEvent> events;
  std::optional<Announcement> announcement;
};

class DoorwayLoop {
 public:
  DoorwayLoop(const DetectorParams& params, const LaserModel& model);
  StepOutput Step(const StepInput& in);

  LoopState state() const { return state_; }
  const std::vector<Track>& tracks() const { return tracker_.tracks(); }
  bool laser_commanded() const { return laser_commanded_; }
  // Laser on-time share over the last window (as commanded; the controller lags by ms).
  double Duty(double now_s) const;
  const std::optional<LaserFrame>& last_laser() const { return last_laser_; }
  const std::optional<Verification>& last_verification() const { return last_verification_; }

 private:
  void Enter(LoopState s, double now_s, const std::string& why, StepOutput* out);
  void SetLaser(bool on, double now_s, StepOutput* out);
  void Fault(const std::string& what, double now_s, StepOutput* out);
  void OnCleanFrame(const StepInput& in, StepOutput* out);
  void OnLaserFrame(const StepInput& in, StepOutput* out);
  void Verify(const CameraFrame& on, const StepInput& in, StepOutput* out);
  std::optional<std::string> DeviceProblem(const StepInput& in) const;

  DetectorParams params_;
  LaserModel model_;
  LoopState state_ = LoopState::kSearch;
  Tracker tracker_;
  DoorwayMemory memory_;
  std::optional<CameraFrame> last_off_;  // the newest clean laser-off frame
  double started_s_ = -1;
  double last_frame_s_ = -1;
  bool laser_commanded_ = false;
  double laser_off_s_ = -1e9;  // when the laser was last commanded off
  std::deque<std::pair<double, double>> laser_spans_;  // commanded on..off, for the duty cycle
  bool duty_blocked_ = false;
  // The verification in hand.
  int verify_track_ = 0;
  cv::Rect2f verify_box_;
  double verify_start_s_ = 0;
  std::optional<double> laser_seen_on_s_;
  // Boxes that failed verification lately: a new track over the same place (the detector
  // loses and finds a false candidate again) inherits their failures, so the laser's duty
  // cycle is not spent on it again and again.
  struct Failed {
    cv::Rect2f box;
    double time_s;
    int failures;
  };
  std::deque<Failed> failed_;
  std::optional<LaserFrame> last_laser_;
  std::optional<Verification> last_verification_;
};

}  // namespace lintel::loop
