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
#include "core/devices/controller.h"
#include "core/devices/glove.h"
#include "core/loop/doorway_loop.h"
#include "core/loop/frame_grabber.h"
#include "core/loop/laser_account.h"
#include "core/loop/loop_host.h"
#include "core/loop/loop_score.h"
#include "core/loop/session_tally.h"
#include "core/record/recording.h"
#include "core/sim/device_server.h"
#include "core/sources/frame_source.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

namespace lintel {

// A scheduled fault of the simulated devices: KIND@START[+DURATION], seconds from the start.
struct SimFault {
  std::string kind;  // unplug, stall, noise, laser-dead, laser-forge
  double start = 0, duration = 0;
  bool begun = false, ended = false;
};
std::optional<SimFault> ParseFault(const std::string& s, std::string* error);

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

// The session's parts, in the order they are made: destroyed in reverse, so the grabber stops
// before its source closes, the controller switches the laser off before its link closes, and
// the simulated devices' folder goes last.
struct LoopSession {
  explicit LoopSession(const CliOptions& cli) : o(cli) {}

  const CliOptions& o;
  Config config;
  std::vector<SimFault> faults;
  bool simulated = false;
  LaserCalibration cal;
  RemovedAtExit sim_dir;
  std::unique_ptr<sim::DeviceServer> server;
  std::string controller_port, glove_port, error;
  SourceOptions options;
  std::unique_ptr<FrameSource> source;
  std::unique_ptr<devices::Controller> controller;
  std::unique_ptr<devices::Glove> glove;
  JsonLog log;
  std::unique_ptr<loop::RecordingWriter> recording;
  // The loop, the laser's account from the controller's reports and the session's counts.
  std::unique_ptr<speech::SpeechThread> speech;  // --speech: declared before the host uses it
  SpeechTally spoken;
  std::unique_ptr<loop::LoopHost> host;
  std::unique_ptr<LoopScorer> scorer;
  std::unique_ptr<loop::FrameGrabber> grabber;
  double t0 = 0;

  // What the ticks keep between them.
  uint64_t ctl_seen = 0, glv_seen = 0;
  std::string camera_error, speech_error;
};

// kExitOk when the session is ready to tick, else the exit code (said on stderr).
int SetUpLoop(const Config& given, LoopSession& s);
// One step: a frame (or 5 ms without one), the devices, the loop, its commands and log. False
// when the session is over (the source ended or the duration is up).
bool TickLoop(LoopSession& s);
// The laser off and confirmed, the summary printed and written, every output committed.
int FinishLoop(LoopSession& s);

}  // namespace lintel
