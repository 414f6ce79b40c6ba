// The host's side of one tick of the closed loop, the same for the chair's runner (real time,
// serial ports) and the simulated-time tests (wires in memory): the controller and glove
// ticked, the laser's on-time taken from the controller's reports, the loop stepped on the
// devices' state, its laser and pan commands sent, a due announcement played on the glove.
// No clock of its own and no I/O beyond the two devices, so a test drives it tick by tick.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/devices/controller.h"
#include "core/devices/glove.h"
#include "core/loop/doorway_loop.h"
#include "core/loop/laser_account.h"
#include "core/loop/session_tally.h"
#include "core/speech/speaker.h"

namespace lintel::loop {

// An announcement the glove accepted (or, with speech alone, handed to speech), with its
// latency from the trigger frame (ms; the wait for the glove's previous pattern left out).
struct GloveNews {
  Announcement announcement;
  double time_s = 0;  // when the glove took it
  double latency_ms = 0;
  bool glove = true;  // false: speech alone (notify.glove off or no glove)
};

struct HostTick {
  StepInput input;    // what the loop stepped on (for a recording)
  StepOutput output;  // what it decided
  std::vector<GloveNews> told;
  std::vector<std::string> glove_errors;     // patterns the glove refused or could not be sent
  std::vector<std::string> reconnected;      // "controller", "glove": a link opened again
  std::vector<speech::SpeechReport> spoken;  // begun, finished, cut, dropped since the last tick
};

// Opens a device's link again after it went away (nullptr while it is not back).
using Reopen = std::function<std::unique_ptr<devices::Transport>()>;

class LoopHost {
 public:
  // `clock` gives the time after a command is sent (the glove's latency is measured to it); a
  // simulated-time caller passes the tick's own time.
  LoopHost(const DetectorParams& params, const LaserModel& model,
           const devices::SafetyLimits& limits, double start_s, std::function<double()> clock,
           Reopen controller, Reopen glove);
  static constexpr double kReconnectS = 0.5;  // a lost link is tried again this often

  // One tick at now_s with the frame that came (if any). The devices must be ticked by this
  // call only, so the reports, the loop's view of them and the laser's account agree.
  HostTick Tick(double now_s, std::optional<CameraFrame> frame, devices::Controller& controller,
                devices::Glove& glove);
  // The end of a session: the laser off and confirmed by the controller's report within
  // wait_s (ticking the controller with `tick`, which returns the time and waits a little).
  void Speak(const HostTick& t, double now_s, const devices::Controller& controller);
  bool SwitchOffAndConfirm(devices::Controller& controller, double wait_s,
                           const std::function<double()>& tick);

  // Speech beside the glove (notify.speech): announcements, withdrawals and safety messages
  // go to it; nullptr (the default) says nothing. Not owned.
  void SetSpeaker(speech::Speaker* speaker) { speaker_ = speaker; }

  DoorwayLoop& machine() { return machine_; }
  const DoorwayLoop& machine() const { return machine_; }
  LaserAccount& laser() { return laser_; }
  const LaserAccount& laser() const { return laser_; }
  SessionTally& tally() { return tally_; }
  const SessionTally& tally() const { return tally_; }
  double last_report_s() const { return last_report_s_; }

 private:
  DoorwayLoop machine_;
  LaserAccount laser_;
  SessionTally tally_;
  std::function<double()> clock_;
  speech::Speaker* speaker_ = nullptr;
  bool stop_latched_ = false;  // the controller's emergency stop, as last seen
  double chair_speed_;
  Reopen reopen_controller_, reopen_glove_;
  size_t last_packets_ = 0;
  double last_report_s_;
  double last_reconnect_s_;
};

}  // namespace lintel::loop
