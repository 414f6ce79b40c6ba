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

// The packets since the last call, to the log and the recording.
void LogPackets(LoopSession& s, const std::deque<devices::PacketLogEntry>& entries, uint64_t serial,
                uint64_t* seen, const char* link) {
  const uint64_t fresh = std::min<uint64_t>(serial - *seen, entries.size());
  *seen = serial;
  for (size_t i = entries.size() - fresh; i < entries.size(); ++i) {
    const auto& e = entries[i];
    nlohmann::json j = {{"t", e.time_s - s.t0},
                        {"event", "packet"},
                        {"link", link},
                        {"dir", e.sent ? "sent" : "received"},
                        {"text", e.text}};
    if (e.problem) {
      j["problem"] = true;
    } else {
      j["bytes"] = Hex(e.packet);
    }
    s.log.Write(j);
    if (s.recording) s.recording->Packet(e.time_s, link, e.sent, e.packet, e.text, e.problem);
  }
}

// A phrase begun, finished, cut or dropped: to the log, the recording and (begun) stdout.
void SaySpoken(LoopSession& s, const speech::SpeechReport& r) {
  s.spoken.Note(r);
  s.log.Write(SpeechJson(r, s.t0));
  if (s.recording)
    s.recording->Speech(
        {r.time_s, speech::ReportKindName(r.kind), r.text, r.u.doorway.value_or(-1), r.why});
  if (r.kind == speech::SpeechReport::Kind::kBegun) {
    std::printf("%7.2f s  says \"%s\"  [%.1f ms from the decision]\n", r.time_s - s.t0,
                r.text.c_str(), r.latency_ms);
    std::fflush(stdout);
  }
}

}  // namespace

std::optional<SimFault> ParseFault(const std::string& s, std::string* error) {
  SimFault f;
  const auto at = s.find('@');
  if (at == std::string::npos) {
    *error = "--sim-fault " + s + ": expected KIND@START[+DURATION]";
    return std::nullopt;
  }
  f.kind = s.substr(0, at);
  if (f.kind != "unplug" && f.kind != "stall" && f.kind != "noise" && f.kind != "laser-dead" &&
      f.kind != "laser-forge") {
    *error = "--sim-fault " + s + ": KIND is unplug, stall, noise, laser-dead or laser-forge";
    return std::nullopt;
  }
  const std::string rest = s.substr(at + 1);
  const auto plus = rest.find('+');
  // Whole strings, finite, not negative: "1x", "nan", "-2" are refused, not half-read.
  auto seconds = [](const std::string& text, double* out) {
    char* end = nullptr;
    *out = std::strtod(text.c_str(), &end);
    return !text.empty() && end && *end == '\0' && std::isfinite(*out) && *out >= 0;
  };
  if (!seconds(rest.substr(0, plus), &f.start) ||
      (plus != std::string::npos && !seconds(rest.substr(plus + 1), &f.duration))) {
    *error = "--sim-fault " + s + ": START and DURATION are seconds, finite and not negative";
    return std::nullopt;
  }
  return f;
}

int SetUpLoop(const Config& given, LoopSession& s) {
  const CliOptions& o = s.o;
  s.config = given;  // the pan limit may be narrowed to the controller's below
  for (const auto& spec : o.sim_faults) {
    auto f = ParseFault(spec, &s.error);
    if (!f) {
      std::cerr << "lintel: " << s.error << "\n";
      return kExitUsage;
    }
    s.faults.push_back(*f);
  }
  s.simulated = o.source.rfind("sim:", 0) == 0;
  if (!o.sim.sim_link.empty()) {
    std::cerr
        << "lintel: loop --sim-link: the loop starts its own simulated devices for a sim: source "
           "and uses the config's devices otherwise; --sim-link is for the detect runner\n";
    return kExitUsage;
  }
  if (!s.simulated && !s.faults.empty()) {
    std::cerr << "lintel: --sim-fault needs the simulated devices (a sim: source)\n";
    return kExitUsage;
  }

  // The laser model: the config's calibration, or (simulated world only) the synthetic one.
  if (!s.config.calibration && !s.simulated) {
    std::cerr << "lintel: the config has no laser calibration; calibrate first (lintel --no-gui "
                 "calibrate ... --save-calibration CONFIG)\n";
    return kExitUsage;
  }
  const auto calibration = ConfigOrSimCalibration(s.config);
  if (!calibration) return kExitCheckFailed;
  s.cal = *calibration;

  // Devices: the simulated ones on ptys, or the chair's from the config. Their folder goes
  // when the run ends (declared first, so it is removed after the server has closed).
  s.options = o.sim;
  if (s.simulated) {
    const sim::SceneLoad scene = sim::ResolveScene(o.source.substr(4));
    if (!scene.scene) {
      std::cerr << "lintel: "
                << (scene.errors.empty() ? o.source + ": no such scene" : scene.errors.front())
                << "\n";
      return kExitCannotOpen;
    }
    const std::string dir =
        (fs::temp_directory_path() / ("lintel-loop-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir);
    s.sim_dir.dir = dir;
    s.server = sim::DeviceServer::Start({dir, *scene.scene, {}, ""}, &s.error);
    if (!s.server) {
      std::cerr << "lintel: simulated devices: " << s.error << "\n";
      return kExitCannotOpen;
    }
    s.controller_port = s.server->controller_path();
    s.glove_port = s.server->glove_path();
    s.options.sim_link = dir;
  } else {
    if (!s.config.devices.controller || !s.config.devices.glove) {
      std::cerr << "lintel: the loop on real devices needs devices.controller and devices.glove in "
                   "the config\n";
      return kExitUsage;
    }
    s.controller_port = s.config.devices.controller->port;
    s.glove_port = s.config.devices.glove->port;
  }
  s.source = OpenSourceSaying(o.source, s.options, s.config);
  if (!s.source) return kExitCannotOpen;
  s.controller = std::make_unique<devices::Controller>(OpenPort(s.controller_port, &s.error),
                                                       s.config.devices.safety, MonotonicS());
  if (!s.controller->link_ok())
    std::cerr << "lintel: controller " << s.controller_port << ": " << s.error << " (retrying)\n";
  s.glove = std::make_unique<devices::Glove>(OpenPort(s.glove_port, &s.error));
  if (!s.glove->link_ok())
    std::cerr << "lintel: glove " << s.glove_port << ": " << s.error << " (retrying)\n";

  if (!o.summary_file.empty() && !CanWriteOutput(o.summary_file, &s.error)) {
    std::cerr << "lintel: --summary " << s.error << "; nothing was run\n";
    return kExitCannotOpen;
  }
  // The session's clock starts here: the outputs' times (the log's, the recording's, the
  // speech WAV files' names) are seconds since t0.
  s.t0 = MonotonicS();
  if (o.speech) s.config.detector.notify.speech = true;
  if (s.config.detector.notify.speech) {  // before any output is opened: nothing is left behind
    s.speech = StartSpeech(o, s.config.detector.notify, s.t0, &s.error);
    if (!s.speech) {
      std::cerr << "lintel: speech: " << s.error << "\n";
      return kExitCannotOpen;
    }
  } else if (!o.speech_wav.empty() || !o.speech_phrases.empty()) {
    std::cerr << "lintel: --speech-wav and --speech-phrases need --speech (or notify.speech)\n";
    return kExitUsage;
  }
  if (!s.log.Open(o.log_file, &s.error)) {
    std::cerr << "lintel: " << s.error << "\n";
    return kExitCannotOpen;
  }
  if (!o.record_file.empty()) {
    s.recording = loop::RecordingWriter::Open(o.record_file, &s.error);
    if (!s.recording) {
      std::cerr << "lintel: " << s.error << "\n";
      return kExitCannotOpen;
    }
  }

  // Centring never asks for more than the controller's safety limits allow (it would wait for
  // a position the controller refuses to reach).
  {
    const devices::SafetyLimits& lim = s.controller->limits();
    const double room = std::max(0, std::min(180 - lim.pan_min, lim.pan_max - 180));
    if (s.config.detector.loop.pan_limit_deg > room) {
      std::fprintf(stderr,
                   "lintel: loop.pan_limit_deg %.0f is beyond the controller's pan limits %d..%d: "
                   "%.0f used\n",
                   s.config.detector.loop.pan_limit_deg, lim.pan_min, lim.pan_max, room);
      s.config.detector.loop.pan_limit_deg = room;
    }
  }
  s.scorer = std::make_unique<LoopScorer>(s.config.detector.verify.min_width,
                                          s.config.detector.verify.max_width);
  s.grabber = std::make_unique<loop::FrameGrabber>(s.source.get(), o.sim_repeat);
  InstallInterruptHandlers();
  if (s.recording) {
    Config used = s.config;
    used.calibration = s.cal;  // replay needs the model this run used
    s.recording->Header({ConfigToJson(used), s.t0, s.source->Description()});
  }
  s.host = std::make_unique<loop::LoopHost>(
      s.config.detector, s.cal.model, s.config.devices.safety, s.t0, MonotonicS,
      [&s] { return OpenPort(s.controller_port, &s.error); },
      [&s] { return OpenPort(s.glove_port, &s.error); });
  s.host->SetSpeaker(s.speech.get());
  s.grabber->Start();
  std::printf("lintel loop: %s, controller %s, glove %s%s\n", s.source->Description().c_str(),
              s.controller_port.c_str(), s.glove_port.c_str(), s.simulated ? " (simulated)" : "");
  std::fflush(stdout);
  return kExitOk;
}

bool TickLoop(LoopSession& s) {
  const CliOptions& o = s.o;
  const double now_before = MonotonicS();
  if (o.duration_s > 0 && now_before - s.t0 >= o.duration_s) return false;
  std::optional<loop::Grabbed> g = s.grabber->Take(5);
  const double now = MonotonicS();
  if (!g && s.grabber->ended()) return false;
  const std::string ce = s.grabber->error();
  if (ce != s.camera_error && !ce.empty()) std::cerr << "lintel: camera: " << ce << "\n";
  s.camera_error = ce;

  // The simulated devices' scheduled faults.
  for (SimFault& f : s.faults) {
    const double t = now - s.t0;
    if (!f.begun && t >= f.start) {
      f.begun = true;
      s.log.Write({{"t", t}, {"event", "injected"}, {"fault", f.kind}, {"duration_s", f.duration}});
      if (f.kind == "unplug") s.server->Unplug();
      if (f.kind == "stall") s.grabber->StallUntil(now + f.duration);
      if (f.kind == "noise")
        s.server->InjectTowardsHost({0x00, 0xFF, 0x81, 0x99, 0x13, 0x81, 0x05, 0x00, 0x07, 0x42});
      if (f.kind == "laser-dead") s.server->SetLaserDead(true);
      if (f.kind == "laser-forge") {  // 81 05 00 01 arriving at the controller, not sent by us
        const auto b = protocol::Encode(protocol::Laser(true));
        s.server->InjectTowardsController({b.begin(), b.end()});
      }
    }
    if (f.begun && !f.ended && t >= f.start + f.duration) {
      f.ended = true;
      if (f.kind == "unplug") s.server->Replug(&s.error);
      if (f.kind == "laser-dead") s.server->SetLaserDead(false);
    }
  }

  std::optional<loop::CameraFrame> frame;
  if (g) {
    frame = g->frame;
    if (g->truth) s.scorer->OnFrame(*g->truth);
  }
  const loop::HostTick t = s.host->Tick(now, std::move(frame), *s.controller, *s.glove);
  if (s.recording) s.recording->Step(t.input);
  for (const std::string& link : t.reconnected)
    s.log.Write({{"t", now - s.t0}, {"event", "reconnected"}, {"link", link}});

  for (const loop::LoopEvent& e : t.output.events) {
    nlohmann::json j = e.ToJson();
    j["t"] = e.time_s - s.t0;
    s.log.Write(j);
    if (const auto* f = e.As<loop::FaultEvent>()) {
      // The loop has commanded the laser off; only the controller's report says it is off,
      // and a silent or lost controller cannot: its lease switches it off by itself.
      std::fprintf(
          stderr, "lintel: %.2f s  fault: %s (laser commanded off; %s)\n", now - s.t0,
          f->what.c_str(),
          s.host->laser().known_off()
              ? "the controller reports it off"
              : ("the controller's lease switches it off within " +
                 std::to_string(int(std::lround(1000 * s.config.devices.safety.laser_lease_s))) +
                 " ms of the last renewal")
                    .c_str());
    }
    if (const auto* st = e.As<loop::StateEvent>(); st && st->why == loop::StateWhy::kDevicesBack)
      std::fprintf(stderr, "lintel: %.2f s  resumed: devices back\n", now - s.t0);
  }
  for (const speech::SpeechReport& r : t.spoken) SaySpoken(s, r);
  if (s.speech) {  // a voice or sound output that failed, or the thread's end, said once
    const std::string se = s.speech->error();
    if (se != s.speech_error && !se.empty()) {
      std::cerr << "lintel: speech: " << se << " (the loop and the glove go on)\n";
      s.log.Write({{"t", now - s.t0}, {"event", "fault"}, {"what", "speech: " + se}});
    }
    s.speech_error = se;
  }
  for (const std::string& why : t.glove_errors)
    s.log.Write({{"t", now - s.t0}, {"event", "fault"}, {"what", "glove: " + why}});
  for (const loop::GloveNews& news : t.told) {
    const loop::Announcement& a = news.announcement;
    s.scorer->OnAnnouncement(a);
    s.log.Write({{"t", news.time_s - s.t0},
                 {"event", "glove"},
                 {"doorway", a.doorway},
                 {"latency_ms", news.latency_ms},
                 {"centred", a.centred},
                 {"glove_wait_ms", 1000 * a.waited_s}});
    std::printf(
        "%7.2f s  %s  [%s; %.0f ms from frame %d to glove%s%s]%s\n", news.time_s - s.t0,
        a.Text().c_str(), a.distance_class.c_str(), news.latency_ms, a.trigger_frame,
        a.centred ? ", centred" : "",
        a.waited_s > 0
            ? (", after " + std::to_string(int(1000 * a.waited_s)) + " ms for the glove").c_str()
            : "",
        s.simulated ? ("  truth: " + s.scorer->Describe(a)).c_str() : "");
    std::fflush(stdout);
  }
  LogPackets(s, s.controller->log(), s.controller->log_serial(), &s.ctl_seen, "controller");
  LogPackets(s, s.glove->log(), s.glove->log_serial(), &s.glv_seen, "glove");
  return true;
}

int FinishLoop(LoopSession& s) {
  const CliOptions& o = s.o;
  // Whatever stopped the loop: the laser goes off first, and the controller confirms it.
  const bool laser_off_at_end = s.host->SwitchOffAndConfirm(*s.controller, 0.5, MonotonicS);
  const double end = MonotonicS();
  LogPackets(s, s.controller->log(), s.controller->log_serial(), &s.ctl_seen, "controller");
  const bool interrupted = InterruptRequested();
  if (s.speech) {
    // The phrase being said is let finish (laser already off), unless the run was stopped.
    if (!interrupted) s.speech->Drain(5);
    s.host->SetSpeaker(nullptr);
    s.speech->Stop();  // joins its thread; whatever was still said is cut
    for (const speech::SpeechReport& r : s.speech->TakeReports()) SaySpoken(s, r);
  }
  const loop::LaserAccount& laser = s.host->laser();
  const loop::SessionTally& tally = s.host->tally();

  const double window = s.config.detector.loop.duty_window_s;
  const double max_duty = laser.duty_max(), on_total = laser.on_total_s(),
               laser_max_span_s = laser.longest_on_s();
  nlohmann::json summary = {
      {"source", Utf8Safe(s.source->Description())},
      {"seconds", end - s.t0},
      {"frames", tally.frames},
      {"frames_dropped", s.grabber->dropped()},
      {"verifications", tally.verifications},
      {"verified", tally.verified},
      {"announcements", tally.announcements},
      {"faults", tally.faults},
      {"latency_ms", loop::LatencyStats::Of(tally.latencies_ms).ToJson()},
      {"latency_centred_ms", loop::LatencyStats::Of(tally.centred_ms).ToJson()},
      {"glove_wait_ms", loop::LatencyStats::Of(tally.glove_wait_ms).ToJson()},
      {"laser",
       {{"duty_max", max_duty},
        {"duty_limit", s.config.detector.loop.laser_duty_max},
        {"on_share", (end > s.t0) ? on_total / (end - s.t0) : 0},
        {"longest_on_s", laser_max_span_s},
        {"off_at_end", laser_off_at_end},
        {"uncommanded_on", s.controller->state().uncommanded_laser}}},
      {"garbage_bytes", s.controller->state().garbage_bytes},
      {"bad_packets", s.controller->state().bad_packets},
      {"interrupted", interrupted},
  };
  for (const auto& [k, n] : tally.fault_kinds) summary["fault_kinds"][k] = n;
  if (s.config.detector.notify.speech) summary["speech"] = s.spoken.ToJson();
  std::printf("%.1f s, %d frames (%zu dropped), %d verifications (%d verified), %d announcements\n",
              end - s.t0, tally.frames, s.grabber->dropped(), tally.verifications, tally.verified,
              tally.announcements);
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
  if (s.config.detector.notify.speech) std::printf("%s\n", s.spoken.Line().c_str());
  std::printf(
      "laser duty cycle: at most %.1f%% over any %.0f s (limit %.0f%%), on %.1f%% of the run, "
      "longest %.2f s\n",
      100 * max_duty, window, 100 * s.config.detector.loop.laser_duty_max,
      100 * summary["laser"]["on_share"].get<double>(), laser_max_span_s);
  if (s.simulated) {
    const LoopScore score = s.scorer->Finish();
    summary["score"] = {{"doors_passed", score.doors_passed},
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
  if (!laser_off_at_end)
    std::fprintf(
        stderr,
        "lintel: the controller did not confirm the laser off at the end (%s); its own lease "
        "switches it off %.0f ms after the last renewal if its firmware honours it\n",
        s.controller->link_ok() ? "no report" : "link down",
        1000 * s.config.devices.safety.laser_lease_s);
  s.log.Write({{"t", end - s.t0}, {"event", "summary"}, {"summary", summary}});
  // Every output is checked: a failed write exits 2 and names the file; the old one stays.
  bool written = true;
  std::string e;
  if (!s.log.Close(&e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (s.recording && !s.recording->Close(&e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (!o.summary_file.empty() &&
      !WriteFileAtomically(o.summary_file, JsonText(summary, 2) + "\n", &e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (!written) return kExitCannotOpen;
  if (!laser_off_at_end) return kExitCheckFailed;
  return interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace lintel
