#include "app/cli/loop_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/interrupt.h"
#include "core/devices/serial_lookup.h"
#include "core/sim/scene_json.h"
#include "core/sources/sim_source.h"
#include "core/util/utf8.h"

namespace lintel {

namespace fs = std::filesystem;
using loop::MonotonicS;

namespace {

std::string Hex(const protocol::Packet& p) {
  char buf[16];
  const auto b = protocol::Encode(p);
  std::snprintf(buf, sizeof buf, "%02X %02X %02X %02X", b[0], b[1], b[2], b[3]);
  return buf;
}

std::unique_ptr<devices::Transport> OpenPort(const std::string& port, std::string* error) {
  const auto path = devices::ResolveSerialPort(port, error);
  return path ? devices::OpenSerial(*path, error) : nullptr;
}

}  // namespace

void LoopSession::Log(double time_s, RunnerEvent::What what) {
  log_.Write(RunnerEvent{time_s - t0_, std::move(what)}.ToJson());
}

// The packets since the last call, to the log and the recording.
void LoopSession::LogPackets(const std::deque<devices::PacketLogEntry>& entries, uint64_t serial,
                             uint64_t* seen, const char* link) {
  const uint64_t fresh = std::min<uint64_t>(serial - *seen, entries.size());
  *seen = serial;
  for (size_t i = entries.size() - fresh; i < entries.size(); ++i) {
    const auto& e = entries[i];
    Log(e.time_s, PacketLogged{link, e.sent, e.text, e.problem, e.problem ? "" : Hex(e.packet)});
    if (recording_) recording_->Packet(e.time_s, link, e.sent, e.packet, e.text, e.problem);
  }
}

// A phrase begun, finished, cut or dropped: to the log, the recording and (begun) stdout.
void LoopSession::SaySpoken(const speech::SpeechReport& r) {
  spoken_.Note(r);
  log_.Write(SpeechJson(r, t0_));
  if (recording_)
    recording_->Speech(
        {r.time_s, speech::ReportKindName(r.kind), r.text, r.u.doorway.value_or(-1), r.why});
  if (r.kind == speech::SpeechReport::Kind::kBegun) {
    std::printf("%7.2f s  says \"%s\"  [%.1f ms from the decision]\n", r.time_s - t0_,
                r.text.c_str(), r.latency_ms);
    std::fflush(stdout);
  }
}

// ---- SetUp ----------------------------------------------------------------------------------

int LoopSession::SetUp(const Config& given) {
  config_ = given;  // the pan limit may be narrowed to the controller's below
  for (int (LoopSession::*step)() : {&LoopSession::ReadFaults, &LoopSession::ChooseLaserModel,
                                     &LoopSession::StartDevices, &LoopSession::OpenOutputs}) {
    if (const int code = (this->*step)(); code != kExitOk) return code;
  }
  LimitPanToController();
  StartLoop();
  return kExitOk;
}

int LoopSession::ReadFaults() {
  for (const auto& spec : o_.sim_faults) {
    auto f = sim::ParseSimFault(spec, &error_);
    if (!f) {
      std::cerr << "lintel: " << error_ << "\n";
      return kExitUsage;
    }
    faults_.push_back({*f});
  }
  simulated_ = o_.source.rfind("sim:", 0) == 0;
  if (!o_.sim.sim_link.empty()) {
    std::cerr
        << "lintel: loop --sim-link: the loop starts its own simulated devices for a sim: source "
           "and uses the config's devices otherwise; --sim-link is for the detect runner\n";
    return kExitUsage;
  }
  if (!simulated_ && !faults_.empty()) {
    std::cerr << "lintel: --sim-fault needs the simulated devices (a sim: source)\n";
    return kExitUsage;
  }
  return kExitOk;
}

// The config's calibration, or (simulated world only) the synthetic one.
int LoopSession::ChooseLaserModel() {
  if (!config_.calibration && !simulated_) {
    std::cerr << "lintel: the config has no laser calibration; calibrate first (lintel --no-gui "
                 "calibrate ... --save-calibration CONFIG)\n";
    return kExitUsage;
  }
  const auto calibration = ConfigOrSimCalibration(config_);
  if (!calibration) return kExitCheckFailed;
  cal_ = *calibration;
  return kExitOk;
}

// The simulated devices' folder goes when the run ends (declared first, so it is removed after
// the server has closed).
int LoopSession::StartDevices() {
  options_ = o_.sim;
  if (simulated_) {
    const sim::SceneLoad scene = sim::ResolveScene(o_.source.substr(4));
    if (!scene.scene) {
      std::cerr << "lintel: "
                << (scene.errors.empty() ? o_.source + ": no such scene" : scene.errors.front())
                << "\n";
      return kExitCannotOpen;
    }
    const std::string dir =
        (fs::temp_directory_path() / ("lintel-loop-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir);
    sim_dir_.dir = dir;
    server_ = sim::DeviceServer::Start({dir, *scene.scene, {}, ""}, &error_);
    if (!server_) {
      std::cerr << "lintel: simulated devices: " << error_ << "\n";
      return kExitCannotOpen;
    }
    controller_port_ = server_->controller_path();
    glove_port_ = server_->glove_path();
    options_.sim_link = dir;
  } else {
    if (!config_.devices.controller || !config_.devices.glove) {
      std::cerr << "lintel: the loop on real devices needs devices.controller and devices.glove in "
                   "the config\n";
      return kExitUsage;
    }
    controller_port_ = config_.devices.controller->port;
    glove_port_ = config_.devices.glove->port;
  }
  source_ = OpenSourceSaying(o_.source, options_, config_);
  if (!source_) return kExitCannotOpen;
  controller_ = std::make_unique<devices::Controller>(OpenPort(controller_port_, &error_),
                                                      config_.devices.safety, MonotonicS());
  if (!controller_->link_ok())
    std::cerr << "lintel: controller " << controller_port_ << ": " << error_ << " (retrying)\n";
  glove_ = std::make_unique<devices::Glove>(OpenPort(glove_port_, &error_));
  if (!glove_->link_ok())
    std::cerr << "lintel: glove " << glove_port_ << ": " << error_ << " (retrying)\n";
  return kExitOk;
}

int LoopSession::OpenOutputs() {
  if (!o_.summary_file.empty() && !CanWriteOutput(o_.summary_file, &error_)) {
    std::cerr << "lintel: --summary " << error_ << "; nothing was run\n";
    return kExitCannotOpen;
  }
  // The session's clock starts here: the outputs' times (the log's, the recording's, the
  // speech WAV files' names) are seconds since t0.
  t0_ = MonotonicS();
  if (o_.speech) config_.detector.notify.speech = true;
  if (config_.detector.notify.speech) {  // before any output is opened: nothing is left behind
    speech_ = StartSpeech(o_, config_.detector.notify, t0_, &error_);
    if (!speech_) {
      std::cerr << "lintel: speech: " << error_ << "\n";
      return kExitCannotOpen;
    }
  } else if (!o_.speech_wav.empty() || !o_.speech_phrases.empty()) {
    std::cerr << "lintel: --speech-wav and --speech-phrases need --speech (or notify.speech)\n";
    return kExitUsage;
  }
  if (!log_.Open(o_.log_file, &error_)) {
    std::cerr << "lintel: " << error_ << "\n";
    return kExitCannotOpen;
  }
  if (!o_.record_file.empty()) {
    recording_ = loop::RecordingWriter::Open(o_.record_file, &error_);
    if (!recording_) {
      std::cerr << "lintel: " << error_ << "\n";
      return kExitCannotOpen;
    }
  }
  return kExitOk;
}

// Centring never asks for more than the controller's safety limits allow (it would wait for a
// position the controller refuses to reach).
void LoopSession::LimitPanToController() {
  const devices::SafetyLimits& lim = controller_->limits();
  const double room = std::max(0, std::min(180 - lim.pan_min, lim.pan_max - 180));
  if (config_.detector.loop.pan_limit_deg > room) {
    std::fprintf(stderr,
                 "lintel: loop.pan_limit_deg %.0f is beyond the controller's pan limits %d..%d: "
                 "%.0f used\n",
                 config_.detector.loop.pan_limit_deg, lim.pan_min, lim.pan_max, room);
    config_.detector.loop.pan_limit_deg = room;
  }
}

void LoopSession::StartLoop() {
  scorer_ = std::make_unique<LoopScorer>(config_.detector.verify.min_width,
                                         config_.detector.verify.max_width);
  grabber_ = std::make_unique<loop::FrameGrabber>(source_.get(), o_.sim_repeat);
  InstallInterruptHandlers();
  if (recording_) {
    Config used = config_;
    used.calibration = cal_;  // replay needs the model this run used
    recording_->Header({ConfigToJson(used), t0_, source_->Description()});
  }
  host_ = std::make_unique<loop::LoopHost>(
      config_.detector, cal_.model, config_.devices.safety, t0_, MonotonicS,
      [this] { return OpenPort(controller_port_, &error_); },
      [this] { return OpenPort(glove_port_, &error_); });
  host_->SetSpeaker(speech_.get());
  grabber_->Start();
  std::printf("lintel loop: %s, controller %s, glove %s%s\n", source_->Description().c_str(),
              controller_port_.c_str(), glove_port_.c_str(), simulated_ ? " (simulated)" : "");
  std::fflush(stdout);
}

// ---- Tick -----------------------------------------------------------------------------------

bool LoopSession::Tick() {
  if (o_.duration_s > 0 && MonotonicS() - t0_ >= o_.duration_s) return false;
  std::optional<loop::Grabbed> g = grabber_->Take(5);
  const double now = MonotonicS();
  if (!g && grabber_->ended()) return false;
  const std::string ce = grabber_->error();
  if (ce != camera_error_ && !ce.empty()) std::cerr << "lintel: camera: " << ce << "\n";
  camera_error_ = ce;
  ApplyFaults(now);

  std::optional<loop::CameraFrame> frame;
  if (g) {
    frame = g->frame;
    if (g->truth) scorer_->OnFrame(*g->truth);
  }
  const loop::HostTick t = host_->Tick(now, std::move(frame), *controller_, *glove_);
  if (recording_) recording_->Step(t.input);
  for (const std::string& link : t.reconnected) Log(now, LinkReconnected{link});
  ReportLoopEvents(t, now);
  for (const speech::SpeechReport& r : t.spoken) SaySpoken(r);
  ReportSpeechFault(now);
  for (const std::string& why : t.glove_errors) Log(now, RunnerFault{"glove: " + why});
  ReportGlove(t);
  LogPackets(controller_->log(), controller_->log_serial(), &ctl_seen_, "controller");
  LogPackets(glove_->log(), glove_->log_serial(), &glv_seen_, "glove");
  return true;
}

// The simulated devices' scheduled faults, begun and ended on the session clock; a stalled
// camera is the frame grabber's, the rest the device server's.
void LoopSession::ApplyFaults(double now) {
  for (ScheduledFault& s : faults_) {
    const sim::SimFault& f = s.fault;
    const double t = now - t0_;
    if (!s.begun && t >= f.start_s) {
      s.begun = true;
      Log(now, FaultInjected{f.kind, f.duration_s});
      if (f.kind == sim::SimFaultKind::kStall) grabber_->StallUntil(now + f.duration_s);
      server_->BeginFault(f.kind);
    }
    if (s.begun && !s.ended && t >= f.start_s + f.duration_s) {
      s.ended = true;
      server_->EndFault(f.kind, &error_);
    }
  }
}

void LoopSession::ReportLoopEvents(const loop::HostTick& t, double now) {
  for (const loop::LoopEvent& e : t.output.events) {
    nlohmann::json j = e.ToJson();
    j["t"] = e.time_s - t0_;
    log_.Write(j);
    if (const auto* f = e.As<loop::FaultEvent>()) {
      // The loop has commanded the laser off; only the controller's report says it is off,
      // and a silent or lost controller cannot: its lease switches it off by itself.
      std::fprintf(
          stderr, "lintel: %.2f s  fault: %s (laser commanded off; %s)\n", now - t0_,
          f->what.c_str(),
          host_->laser().known_off()
              ? "the controller reports it off"
              : ("the controller's lease switches it off within " +
                 std::to_string(int(std::lround(1000 * config_.devices.safety.laser_lease_s))) +
                 " ms of the last renewal")
                    .c_str());
    }
    if (const auto* st = e.As<loop::StateEvent>(); st && st->why == loop::StateWhy::kDevicesBack)
      std::fprintf(stderr, "lintel: %.2f s  resumed: devices back\n", now - t0_);
  }
}

// A voice or sound output that failed, or the speech thread's end, said once.
void LoopSession::ReportSpeechFault(double now) {
  if (!speech_) return;
  const std::string se = speech_->error();
  if (se != speech_error_ && !se.empty()) {
    std::cerr << "lintel: speech: " << se << " (the loop and the glove go on)\n";
    Log(now, RunnerFault{"speech: " + se});
  }
  speech_error_ = se;
}

void LoopSession::ReportGlove(const loop::HostTick& t) {
  for (const loop::GloveNews& news : t.told) {
    const loop::Announcement& a = news.announcement;
    scorer_->OnAnnouncement(a);
    Log(news.time_s, GloveTold{a.doorway, news.latency_ms, a.centred, 1000 * a.waited_s});
    std::printf(
        "%7.2f s  %s  [%s; %.0f ms from frame %d to glove%s%s]%s\n", news.time_s - t0_,
        a.Text().c_str(), a.distance_class.c_str(), news.latency_ms, a.trigger_frame,
        a.centred ? ", centred" : "",
        a.waited_s > 0
            ? (", after " + std::to_string(int(1000 * a.waited_s)) + " ms for the glove").c_str()
            : "",
        simulated_ ? ("  truth: " + scorer_->Describe(a)).c_str() : "");
    std::fflush(stdout);
  }
}

// ---- Finish ---------------------------------------------------------------------------------

int LoopSession::Finish() {
  // Whatever stopped the loop: the laser goes off first, and the controller confirms it.
  const bool laser_off_at_end = host_->SwitchOffAndConfirm(*controller_, 0.5, MonotonicS);
  const double end = MonotonicS();
  LogPackets(controller_->log(), controller_->log_serial(), &ctl_seen_, "controller");
  const bool interrupted = InterruptRequested();
  if (speech_) {
    // The phrase being said is let finish (laser already off), unless the run was stopped.
    if (!interrupted) speech_->Drain(5);
    host_->SetSpeaker(nullptr);
    speech_->Stop();  // joins its thread; whatever was still said is cut
    for (const speech::SpeechReport& r : speech_->TakeReports()) SaySpoken(r);
  }
  nlohmann::json summary = Summary(end, laser_off_at_end, interrupted);
  PrintSummary(summary);
  if (simulated_) ScoreAgainstTruth(&summary);
  if (!laser_off_at_end)
    std::fprintf(
        stderr,
        "lintel: the controller did not confirm the laser off at the end (%s); its own lease "
        "switches it off %.0f ms after the last renewal if its firmware honours it\n",
        controller_->link_ok() ? "no report" : "link down",
        1000 * config_.devices.safety.laser_lease_s);
  Log(end, SessionSummary{summary});
  if (const int code = CommitOutputs(summary); code != kExitOk) return code;
  if (!laser_off_at_end) return kExitCheckFailed;
  return interrupted ? kExitInterrupted : kExitOk;
}

nlohmann::json LoopSession::Summary(double end, bool laser_off_at_end, bool interrupted) const {
  const loop::LaserAccount& laser = host_->laser();
  const loop::SessionTally& tally = host_->tally();
  nlohmann::json summary = {
      {"source", Utf8Safe(source_->Description())},
      {"seconds", end - t0_},
      {"frames", tally.frames},
      {"frames_dropped", grabber_->dropped()},
      {"verifications", tally.verifications},
      {"verified", tally.verified},
      {"announcements", tally.announcements},
      {"faults", tally.faults},
      {"latency_ms", loop::LatencyStats::Of(tally.latencies_ms).ToJson()},
      {"latency_centred_ms", loop::LatencyStats::Of(tally.centred_ms).ToJson()},
      {"glove_wait_ms", loop::LatencyStats::Of(tally.glove_wait_ms).ToJson()},
      {"laser",
       {{"duty_max", laser.duty_max()},
        {"duty_limit", config_.detector.loop.laser_duty_max},
        {"on_share", (end > t0_) ? laser.on_total_s() / (end - t0_) : 0},
        {"longest_on_s", laser.longest_on_s()},
        {"off_at_end", laser_off_at_end},
        {"uncommanded_on", controller_->state().uncommanded_laser}}},
      {"garbage_bytes", controller_->state().garbage_bytes},
      {"bad_packets", controller_->state().bad_packets},
      {"interrupted", interrupted},
  };
  for (const auto& [k, n] : tally.fault_kinds) summary["fault_kinds"][k] = n;
  if (config_.detector.notify.speech) summary["speech"] = spoken_.ToJson();
  return summary;
}

void LoopSession::PrintSummary(const nlohmann::json& summary) const {
  const loop::SessionTally& tally = host_->tally();
  std::printf("%.1f s, %d frames (%zu dropped), %d verifications (%d verified), %d announcements\n",
              summary["seconds"].get<double>(), tally.frames, grabber_->dropped(),
              tally.verifications, tally.verified, tally.announcements);
  std::printf(
      "latency from frame to glove: median %.0f ms, p95 %.0f ms (%zu announcements); centred "
      "first: "
      "median %.0f ms, p95 %.0f ms (%zu)\n",
      loop::Percentile(tally.latencies_ms, 0.5), loop::Percentile(tally.latencies_ms, 0.95),
      tally.latencies_ms.size(), loop::Percentile(tally.centred_ms, 0.5),
      loop::Percentile(tally.centred_ms, 0.95), tally.centred_ms.size());
  if (!tally.glove_wait_ms.empty())
    std::printf(
        "announcements that waited for the glove's previous pattern: %zu, median %.0f ms, max %.0f "
        "ms\n",
        tally.glove_wait_ms.size(), loop::Percentile(tally.glove_wait_ms, 0.5),
        loop::Percentile(tally.glove_wait_ms, 1.0));
  if (config_.detector.notify.speech) std::printf("%s\n", spoken_.Line().c_str());
  const nlohmann::json& laser = summary["laser"];
  std::printf(
      "laser duty cycle: at most %.1f%% over any %.0f s (limit %.0f%%), on %.1f%% of the run, "
      "longest %.2f s\n",
      100 * laser["duty_max"].get<double>(), config_.detector.loop.duty_window_s,
      100 * config_.detector.loop.laser_duty_max, 100 * laser["on_share"].get<double>(),
      laser["longest_on_s"].get<double>());
}

void LoopSession::ScoreAgainstTruth(nlohmann::json* summary) const {
  const LoopScore score = scorer_->Finish();
  (*summary)["score"] = {{"doors_passed", score.doors_passed},
                         {"doors_announced", score.doors_announced},
                         {"recall", score.Recall()},
                         {"wrong_side", score.wrong_side},
                         {"trap_announcements", score.trap_announcements},
                         {"false_announcements", score.false_announcements},
                         {"duplicate_announcements", score.duplicate_announcements},
                         {"repeat_announcements", score.repeat_announcements},
                         {"doors_other_width", score.doors_other_width},
                         {"missed", score.missed}};
  std::printf(
      "doorways passed within 3 m: %d, announced %d (%.1f%%), wrong side %d, duplicates %d, "
      "re-announced after a class change %d\n",
      score.doors_passed, score.doors_announced, 100 * score.Recall(), score.wrong_side,
      score.duplicate_announcements, score.repeat_announcements);
  std::printf("announcements of traps %d, of nothing %d%s\n", score.trap_announcements,
              score.false_announcements,
              score.doors_other_width
                  ? (" (" + std::to_string(score.doors_other_width) +
                     " doorways wider or narrower than verification accepts left out)")
                        .c_str()
                  : "");
  for (const auto& m : score.missed) std::printf("  missed: %s\n", m.c_str());
}

// Every output is checked: a failed write exits 2 and names the file; the old one stays.
int LoopSession::CommitOutputs(const nlohmann::json& summary) {
  bool written = true;
  std::string e;
  if (!log_.Close(&e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (recording_ && !recording_->Close(&e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (!o_.summary_file.empty() &&
      !WriteFileAtomically(o_.summary_file, JsonText(summary, 2) + "\n", &e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  return written ? kExitOk : kExitCannotOpen;
}

}  // namespace lintel
