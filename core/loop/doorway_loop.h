// The closed loop that runs on the chair (the thesis's Figure 3.1) as a pure state machine:
// camera frames and the devices' state go in, commands (laser, glove) and events come out.
// No I/O and no clock of its own, so a recorded session replays to the same decisions.
//
//   Search  - candidate search on every laser-off frame; candidates tracked; one that has
//             persisted loop.persist_frames is verified (if the laser's duty cycle allows;
//             once loop.reserve_from of it is spent, loop.reserve_persist_frames). The vanishing
//             point follows the camera's own turns: the tracks through a centring, and the
//             places refused before (retry_policy.h says when one is measured again).
//   Verify  - a candidate near the edge of the view is centred first (pan, wait until the unit
//             is steady: that frame is the laser-off frame); laser on; the first frame that
//             starts loop.settle_ms after the controller reports it on is the laser-on frame;
//             laser off; range; verify every established candidate in view; pan home.
//   Notify  - a verified doorway within loop.announce_max_m is announced on the glove (its
//             direction and distance), once per approach and again only when its direction or
//             distance class changes. One pattern at a time: news that comes while the glove
//             plays waits (nearest first), followed at the chair's speed, and is dropped if the
//             doorway is passed or its next verification fails. A candidate that failed is
//             never announced.
//   Safe    - a stalled camera, a lost or silent controller: laser off, say why, wait, resume.
#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/laser/laser_frame.h"
#include "core/loop/doorway_memory.h"
#include "core/loop/loop_events.h"
#include "core/loop/tracker.h"
#include "core/params/params.h"
#include "core/protocol/glove_protocol.h"
#include "core/record/step.h"

namespace lintel::loop {

struct Announcement {
  int doorway = 0;
  double time_s = 0;
  double distance_m = 0, bearing_deg = 0, width_m = 0;  // chair frame, bearing + left
  devices::Direction direction = devices::Direction::kAhead;
  std::string distance_class;
  int trigger_frame = 0;      // the frame the verification was decided on
  double trigger_time_s = 0;  // its capture time: the latency runs from here
  bool centred = false;       // the pan unit turned to the doorway first
  // As measured (the laser-off frame; chair frame), before being followed while the glove was
  // busy with another doorway's pattern for waited_s.
  int measured_frame = 0;
  double measured_distance_m = 0, measured_bearing_deg = 0;
  double waited_s = 0;
  std::string Text() const;  // "doorway on the left (ahead-left), 2.4 m, 0.91 m wide"
};

// What the loop asks of the devices, in order: the laser on or off, the pan unit to an angle,
// or the glove to play a verified doorway's pattern (with the news it tells).
struct LaserCommand {
  bool on = false;
};
struct PanCommand {
  int pan = 180;  // protocol degrees (180 ahead, + left)
};
struct GloveCommand {
  protocol::GlovePattern pattern;
  Announcement announcement;
};
using Command = std::variant<LaserCommand, PanCommand, GloveCommand>;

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
  // Frames the candidate search ran on, and when it last did: a loop that goes on receiving
  // frames and never searches (nor verifies) is blind, whatever its state says.
  int frames_searched() const { return frames_searched_; }
  double last_search_s() const { return last_search_s_; }
  // Laser on-time share over the last window (as commanded; the controller lags by ms).
  double Duty(double now_s) const;
  const std::optional<LaserFrame>& last_laser() const { return last_laser_; }
  const std::optional<Verification>& last_verification() const { return last_verification_; }

 private:
  // Changes state with a StateEvent (returned, for the caller to fill in); nullptr if unchanged.
  StateEvent* Enter(LoopState s, double now_s, StateWhy why, const std::string& text,
                    StepOutput* out);
  void SetLaser(bool on, double now_s, StepOutput* out);
  void Fault(const FaultEvent& fault, double now_s, StepOutput* out);
  void OnCleanFrame(const StepInput& in, StepOutput* out);
  void OnLaserFrame(const StepInput& in, StepOutput* out);
  void Verify(const CameraFrame& on, const StepInput& in, StepOutput* out);
  std::optional<FaultEvent> DeviceProblem(const StepInput& in, bool stray) const;
  bool PanSteady(const StepInput& in) const;
  void SetPan(int pan, StepOutput* out);
  void PanHome(StepOutput* out);
  void Turned(double turn_deg);  // the tracks' boxes follow a turn of the camera (+ left)
  bool NeedsCentring(const cv::Rect2f& box) const;  // its outer jamb near the edge of the view
  void StartLaser(const CameraFrame& f, StepOutput* out);
  void AnnouncePending(const StepInput& in, StepOutput* out);
  // A verified doorway can be told: the glove (notify.glove) is connected, or speech is on.
  bool Notifiable(const StepInput& in) const;
  // A verification the devices did not let finish: said why, no failure counted; then as
  // EndVerification.
  void TimedOut(const std::string& why, StateWhy state_why, const std::string& state_text,
                double now_s, StepOutput* out);
  // The one way back from Verify to Search: laser off, the verification in hand dropped, the
  // pan unit home.
  void EndVerification(StateWhy why, const std::string& text, double now_s, StepOutput* out);

  DetectorParams params_;
  LaserModel model_;
  LoopState state_ = LoopState::kSearch;
  Tracker tracker_;
  DoorwayMemory memory_;
  std::optional<CameraFrame> last_off_;  // the newest clean laser-off frame
  std::vector<cv::Rect2f> off_boxes_;    // and its candidates
  double started_s_ = -1;
  double last_frame_s_ = -1;
  bool laser_commanded_ = false;
  double laser_off_s_ = -1e9;          // when the laser was last commanded off
  double laser_reported_on_s_ = -1e9;  // the last step the controller reported it on
  std::deque<std::pair<double, double>> laser_spans_;  // commanded on..off, for the duty cycle
  std::deque<std::pair<double, double>> stray_spans_;  // reported on while not commanded
  double last_step_s_ = -1;
  bool duty_blocked_ = false;
  // The verification in hand: there is one exactly while the state is Verify, and every way
  // out of it (measured, timed out, abandoned by a fault) goes through EndVerification or
  // Fault, which switch the laser off and drop it, so nothing of one verification (the time
  // its laser was seen on, an aim in progress) can leak into the next.
  struct InHand {
    int track = 0;
    cv::Rect2f box;
    int trigger_frame = 0;
    double trigger_time_s = 0;
    bool centred = false;  // the pan unit turns to the candidate first
    bool aiming = false;   // ...and has not arrived yet
    double aim_start_s = 0;
    double laser_start_s = -1;              // the laser commanded on for this pair (< 0: not yet)
    std::optional<double> laser_seen_on_s;  // reported on after that command
  };
  std::optional<InHand> hand_;
  size_t uncommanded_seen_ = 0;  // the controller link's count of stray laser-on reports
  FaultKind safe_kind_ = FaultKind::kCameraStalled;  // what made the loop safe
  int frames_searched_ = 0;
  double last_search_s_ = -1e9;
  // The pan unit, protocol degrees: where it was sent, as last reported (and since when), and
  // where it pointed for the tracks' boxes.
  int pan_target_ = 180, seen_pan_ = 180, tracker_pan_ = 180;
  double pan_changed_s_ = -1e9;
  // Boxes that failed verification lately: a new track over the same place (the detector
  // loses and finds a false candidate again) inherits their failures, so the laser's duty
  // cycle is not spent on it again and again.
  struct Failed {
    cv::Rect2f box;
    double time_s;
    int failures;
    std::optional<double> vp_u;  // the vanishing point's column then (turned with the pan)
    // Its sides were on facing walls: the box spanned the corridor itself. A candidate mostly
    // inside its columns (the corridor's far part, seen again as other jambs) waits while it
    // stays there; a door coming nearer leaves it towards its own wall.
    bool across = false;
  };
  std::deque<Failed> failed_;
  cv::Rect2f FailedBoxNow(const Failed& x) const;  // where its box would be in this frame
  bool InCorridor(const Track& t) const;           // inside a box that spanned the corridor
  // The corridor's vanishing point's column in the last off frame (px; none when not found).
  // It moves with the camera's yaw (a turn of the chair, a sway of the camera) as the boxes
  // do, so a failed box kept relative to it is found again over the same place.
  std::optional<double> off_vp_u_;
  double glove_busy_until_s_ = -1e9;  // the pattern last sent ends then
  // Verified doorways whose news waits for the glove (one pattern at a time, nearest first).
  struct Pending {
    Announcement news;  // as measured; where it is now is filled in when it is said
    double verified_s;
  };
  std::vector<Pending> pending_;
  std::optional<LaserFrame> last_laser_;
  std::optional<Verification> last_verification_;
};

}  // namespace lintel::loop
