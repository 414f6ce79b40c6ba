// One run of `lintel --no-gui loop`: the closed loop as it runs on the chair, in real time. By
// default on the synthetic corridor with the simulated controller and glove on pseudo-terminals
// (started here); with a config whose devices section names the ports and camera, on the
// chair. Set up, then ticked until the source ends, the duration is up or a signal comes, then
// finished: the laser off (confirmed), the summary, every output committed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/loop_speech.h"
#include "app/cli/removed_at_exit.h"
#include "app/cli/runner_events.h"
#include "core/devices/controller.h"
#include "core/devices/glove.h"
#include "core/loop/loop_host.h"
#include "core/record/recording.h"
#include "core/rig/frame_grabber.h"
#include "core/sim/device_server.h"
#include "core/sim/sim_fault.h"
#include "core/simlab/loop_score.h"
#include "core/sources/frame_source.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

namespace lintel {

// JSON lines to FILE.partial, renamed over FILE when the session ends with its summary (a
// session stopped by a signal ends that way too); a failed write keeps the old FILE.
class JsonLog {
 public:
  bool Open(const std::string& path, std::string* error) {
    return path.empty() || out_.Open(path, error);
  }
  void Write(const nlohmann::json& j) {
    if (out_.is_open()) out_.Write(JsonText(j) + "\n");
  }
  bool Close(std::string* error) { return !out_.is_open() || out_.Commit(error); }

 private:
  OutputFile out_;
};

class LoopSession {
 public:
  explicit LoopSession(const LoopArgs& cli) : o_(cli) {}

  // kExitOk when the session is ready to tick, else the exit code (said on stderr).
  int SetUp(const Config& given);
  // One step: a frame (or 5 ms without one), the devices, the loop, its commands and log.
  // False when the session is over (the source ended or the duration is up).
  bool Tick();
  // The laser off and confirmed, the summary printed and written, every output committed.
  int Finish();

 private:
  struct ScheduledFault {
    sim::SimFault fault;
    bool begun = false, ended = false;
  };

  // SetUp, in order.
  int ReadFaults();
  int ChooseLaserModel();
  int StartDevices();  // the simulated ones on ptys, or the chair's from the config
  int OpenOutputs();   // the summary's folder checked, speech, the log, the recording
  void LimitPanToController();
  void StartLoop();  // the scorer, the camera thread, the recording's header, the host

  // Tick's steps.
  void ApplyFaults(double now);
  void ReportLoopEvents(const loop::HostTick& t, double now);
  void ReportSpeechFault(double now);
  void ReportGlove(const loop::HostTick& t);
  void LogPackets(const std::deque<devices::PacketLogEntry>& entries, uint64_t serial,
                  uint64_t* seen, const char* link);
  void SaySpoken(const speech::SpeechReport& r);
  void Log(double time_s, RunnerEvent::What what);  // time_s on the session clock

  // Finish's steps.
  nlohmann::json Summary(double end, bool laser_off_at_end, bool interrupted) const;
  void PrintSummary(const nlohmann::json& summary) const;
  void ScoreAgainstTruth(nlohmann::json* summary) const;
  int CommitOutputs(const nlohmann::json& summary);

  // The session's parts, in the order they are made: destroyed in reverse, so the grabber
  // stops before its source closes, the controller switches the laser off before its link
  // closes, and the simulated devices' folder goes last.
  const LoopArgs& o_;
  Config config_;
  std::vector<ScheduledFault> faults_;
  bool simulated_ = false;
  LaserCalibration cal_;
  RemovedAtExit sim_dir_;
  std::unique_ptr<sim::DeviceServer> server_;
  std::string controller_port_, glove_port_, error_;
  SourceOptions options_;
  std::unique_ptr<FrameSource> source_;
  std::unique_ptr<devices::Controller> controller_;
  std::unique_ptr<devices::Glove> glove_;
  JsonLog log_;
  std::unique_ptr<loop::RecordingWriter> recording_;
  // The loop, the laser's account from the controller's reports and the session's counts.
  std::unique_ptr<speech::SpeechThread> speech_;  // --speech: declared before the host uses it
  SpeechTally spoken_;
  std::unique_ptr<loop::LoopHost> host_;
  std::unique_ptr<LoopScorer> scorer_;
  std::unique_ptr<loop::FrameGrabber> grabber_;
  double t0_ = 0;

  // What the ticks keep between them.
  uint64_t ctl_seen_ = 0, glv_seen_ = 0;
  std::string camera_error_, speech_error_;
};

}  // namespace lintel
