// `lintel --no-gui loop`: the closed loop as it runs on the chair, in real time. By default
// on the synthetic corridor with the simulated controller and glove on pseudo-terminals
// (started here); with a config whose devices section names the ports and camera, on the
// chair. Logs every state change, packet, verification and announcement as JSON lines, and
// prints a line for each announced doorway.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/removed_at_exit.h"
#include "app/interrupt.h"
#include "core/loop/loop_score.h"
#include "core/atomic_file.h"
#include "core/devices/controller.h"
#include "core/devices/glove.h"
#include "core/devices/serial_lookup.h"
#include "core/frame_source.h"
#include "core/loop/doorway_loop.h"
#include "core/loop/frame_grabber.h"
#include "core/loop/laser_account.h"
#include "core/loop/recording.h"
#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"
#include "core/sim_source.h"

namespace lintel {

namespace fs = std::filesystem;
using loop::MonotonicS;

namespace {

constexpr double kReconnectS = 0.5;

std::string Hex(const protocol::Packet& p) {
  char buf[16];
  const auto b = protocol::Encode(p);
  std::snprintf(buf, sizeof buf, "%02X %02X %02X %02X", b[0], b[1], b[2], b[3]);
  return buf;
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[size_t(std::min<double>(double(v.size() - 1), std::round(q * double(v.size() - 1))))];
}

// A scheduled fault of the simulated devices: KIND@START[+DURATION], seconds from the start.
struct SimFault {
  std::string kind;  // unplug, stall, noise, laser-dead, laser-forge
  double start = 0, duration = 0;
  bool begun = false, ended = false;
};

std::optional<SimFault> ParseFault(const std::string& s, std::string* error) {
  SimFault f;
  const auto at = s.find('@');
  if (at == std::string::npos) {
    *error = "--sim-fault " + s + ": expected KIND@START[+DURATION]";
    return std::nullopt;
  }
  f.kind = s.substr(0, at);
  if (f.kind != "unplug" && f.kind != "stall" && f.kind != "noise" && f.kind != "laser-dead" && f.kind != "laser-forge") {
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

// JSON lines to FILE.partial, renamed over FILE when the session ends with its summary (a
// session stopped by a signal ends that way too); a failed write keeps the old FILE.
class JsonLog {
 public:
  bool Open(const std::string& path, std::string* error) {
    return path.empty() || out_.Open(path, error);
  }
  void Write(const nlohmann::json& j) {
    if (out_.is_open()) out_.Write(j.dump() + "\n");
  }
  bool Close(std::string* error) { return !out_.is_open() || out_.Commit(error); }

 private:
  OutputFile out_;
};

}  // namespace

int RunLoop(const CliOptions& o, const Config& given) {
  if (!o.replay_file.empty()) return RunReplay(o, given);
  Config config = given;  // the pan limit may be narrowed to the controller's below
  std::vector<SimFault> faults;
  for (const auto& spec : o.sim_faults) {
    std::string error;
    auto f = ParseFault(spec, &error);
    if (!f) {
      std::cerr << "lintel: " << error << "\n";
      return kExitUsage;
    }
    faults.push_back(*f);
  }
  const bool simulated = o.source.rfind("sim:", 0) == 0;
  if (!o.sim.sim_link.empty()) {
    std::cerr << "lintel: loop --sim-link: the loop starts its own simulated devices for a sim: source "
                 "and uses the config's devices otherwise; --sim-link is for the detect runner\n";
    return kExitUsage;
  }
  if (!simulated && !faults.empty()) {
    std::cerr << "lintel: --sim-fault needs the simulated devices (a sim: source)\n";
    return kExitUsage;
  }

  // The laser model: the config's calibration, or (simulated world only) the synthetic one.
  if (!config.calibration && !simulated) {
    std::cerr << "lintel: the config has no laser calibration; calibrate first (lintel --no-gui "
                 "calibrate ... --save-calibration CONFIG)\n";
    return kExitUsage;
  }
  const auto calibration = ConfigOrSimCalibration(config);
  if (!calibration) return kExitCheckFailed;
  const LaserCalibration cal = *calibration;

  // Devices: the simulated ones on ptys, or the chair's from the config. Their folder goes
  // when the run ends (declared first, so it is removed after the server has closed).
  RemovedAtExit sim_dir;
  std::unique_ptr<sim::DeviceServer> server;
  std::string controller_port, glove_port, error;
  SourceOptions options = o.sim;
  if (simulated) {
    const sim::SceneLoad scene = sim::ResolveScene(o.source.substr(4));
    if (!scene.scene) {
      std::cerr << "lintel: " << (scene.errors.empty() ? o.source + ": no such scene" : scene.errors.front()) << "\n";
      return kExitCannotOpen;
    }
    const std::string dir = (fs::temp_directory_path() / ("lintel-loop-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir);
    sim_dir.dir = dir;
    server = sim::DeviceServer::Start({dir, *scene.scene, {}, ""}, &error);
    if (!server) {
      std::cerr << "lintel: simulated devices: " << error << "\n";
      return kExitCannotOpen;
    }
    controller_port = server->controller_path();
    glove_port = server->glove_path();
    options.sim_link = dir;
  } else {
    if (!config.devices.controller || !config.devices.glove) {
      std::cerr << "lintel: the loop on real devices needs devices.controller and devices.glove in the config\n";
      return kExitUsage;
    }
    controller_port = config.devices.controller->port;
    glove_port = config.devices.glove->port;
  }
  std::unique_ptr<FrameSource> source = OpenSourceSaying(o.source, options, config);
  if (!source) return kExitCannotOpen;
  auto open_port = [](const std::string& port, std::string* e) -> std::unique_ptr<devices::Transport> {
    const auto path = devices::ResolveSerialPort(port, e);
    return path ? devices::OpenSerial(*path, e) : nullptr;
  };
  devices::Controller controller(open_port(controller_port, &error), config.devices.safety);
  if (!controller.link_ok()) std::cerr << "lintel: controller " << controller_port << ": " << error << " (retrying)\n";
  devices::Glove glove(open_port(glove_port, &error));
  if (!glove.link_ok()) std::cerr << "lintel: glove " << glove_port << ": " << error << " (retrying)\n";

  JsonLog log;
  if (!log.Open(o.log_file, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  std::unique_ptr<loop::RecordingWriter> recording;
  if (!o.record_file.empty()) {
    recording = loop::RecordingWriter::Open(o.record_file, &error);
    if (!recording) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
  }

  // Centring never asks for more than the controller's safety limits allow (it would wait for
  // a position the controller refuses to reach).
  {
    const devices::SafetyLimits& lim = controller.limits();
    const double room = std::max(0, std::min(180 - lim.pan_min, lim.pan_max - 180));
    if (config.detector.loop.pan_limit_deg > room) {
      std::fprintf(stderr, "lintel: loop.pan_limit_deg %.0f is beyond the controller's pan limits %d..%d: %.0f used\n",
                   config.detector.loop.pan_limit_deg, lim.pan_min, lim.pan_max, room);
      config.detector.loop.pan_limit_deg = room;
    }
  }
  loop::DoorwayLoop machine(config.detector, cal.model);
  LoopScorer scorer(config.detector.verify.min_width, config.detector.verify.max_width);
  loop::FrameGrabber grabber(source.get(), o.sim_repeat);
  InstallInterruptHandlers();
  const double t0 = MonotonicS();
  if (recording) {
    Config used = config;
    used.calibration = cal;  // replay needs the model this run used
    recording->Header({ConfigToJson(used), t0, source->Description()});
  }
  grabber.Start();
  std::printf("lintel loop: %s, controller %s, glove %s%s\n", source->Description().c_str(),
              controller_port.c_str(), glove_port.c_str(), simulated ? " (simulated)" : "");
  std::fflush(stdout);

  uint64_t ctl_seen = 0, glv_seen = 0;
  size_t last_packets = 0;
  double last_report_s = t0, last_reconnect_s = t0;
  // From the frame a verification was decided on to the glove packet, less any wait for the
  // glove to finish another doorway's pattern: measured straight ahead, or centred first.
  std::vector<double> latencies_ms, centred_ms, glove_wait_ms;
  int announcements = 0, verifications = 0, verified = 0, faults_logged = 0, frames = 0;
  std::map<std::string, int> fault_kinds;
  // The laser's on-time from the controller's reports, for the duty cycle and the total.
  loop::LaserAccount laser(t0, config.devices.safety.laser_lease_s, config.detector.loop.duty_window_s);
  size_t uncommanded_seen = 0;
  std::string camera_error;
  loop::StepInput last_input;

  auto log_packets = [&](const std::deque<devices::PacketLogEntry>& entries, uint64_t serial, uint64_t* seen, const char* link) {
    const uint64_t fresh = std::min<uint64_t>(serial - *seen, entries.size());
    *seen = serial;
    for (size_t i = entries.size() - fresh; i < entries.size(); ++i) {
      const auto& e = entries[i];
      nlohmann::json j = {{"t", e.time_s - t0}, {"event", "packet"}, {"link", link}, {"dir", e.sent ? "sent" : "received"}, {"text", e.text}};
      if (e.problem) {
        j["problem"] = true;
      } else {
        j["bytes"] = Hex(e.packet);
      }
      log.Write(j);
      if (recording) recording->Packet(e.time_s, link, e.sent, e.packet, e.text, e.problem);
    }
  };

  while (!InterruptRequested()) {
    const double now_before = MonotonicS();
    if (o.duration_s > 0 && now_before - t0 >= o.duration_s) break;
    std::optional<loop::Grabbed> g = grabber.Take(5);
    const double now = MonotonicS();
    if (!g && grabber.ended()) break;
    const std::string ce = grabber.error();
    if (ce != camera_error && !ce.empty()) std::cerr << "lintel: camera: " << ce << "\n";
    camera_error = ce;

    // The simulated devices' scheduled faults.
    for (SimFault& f : faults) {
      const double t = now - t0;
      if (!f.begun && t >= f.start) {
        f.begun = true;
        log.Write({{"t", t}, {"event", "injected"}, {"fault", f.kind}, {"duration_s", f.duration}});
        if (f.kind == "unplug") server->Unplug();
        if (f.kind == "stall") grabber.StallUntil(now + f.duration);
        if (f.kind == "noise") server->InjectTowardsHost({0x00, 0xFF, 0x81, 0x99, 0x13, 0x81, 0x05, 0x00, 0x07, 0x42});
        if (f.kind == "laser-dead") server->SetLaserDead(true);
        if (f.kind == "laser-forge") {  // 81 05 00 01 arriving at the controller, not sent by us
          const auto b = protocol::Encode(protocol::Laser(true));
          server->InjectTowardsController({b.begin(), b.end()});
        }
      }
      if (f.begun && !f.ended && t >= f.start + f.duration) {
        f.ended = true;
        if (f.kind == "unplug") server->Replug(&error);
        if (f.kind == "laser-dead") server->SetLaserDead(false);
      }
    }

    controller.Tick(now, 0);
    glove.Tick(now, 0);
    // A link that went away is opened again as soon as its device is back.
    if (now - last_reconnect_s >= kReconnectS) {
      last_reconnect_s = now;
      if (!controller.link_ok())
        if (auto t = open_port(controller_port, &error)) {
          controller.Attach(std::move(t), now);
          log.Write({{"t", now - t0}, {"event", "reconnected"}, {"link", "controller"}});
        }
      if (!glove.link_ok())
        if (auto t = open_port(glove_port, &error)) {
          glove.Attach(std::move(t), now);
          log.Write({{"t", now - t0}, {"event", "reconnected"}, {"link", "glove"}});
        }
    }
    const auto& cs = controller.state();
    if (cs.packets != last_packets) {
      last_packets = cs.packets;
      last_report_s = now;
    }
    // Laser as reported (the controller's word, not our command).
    laser.Observe(now, controller.link_ok(), cs.laser);
    if (cs.uncommanded_laser != uncommanded_seen) {
      uncommanded_seen = cs.uncommanded_laser;
      ++faults_logged;
      ++fault_kinds["laser on without a command"];
      log.Write({{"t", now - t0}, {"event", "fault"}, {"what", "laser: reported on without a command (a forged or corrupted packet?); switched off"}});
      std::fprintf(stderr, "lintel: %.2f s  fault: the controller reported the laser on without a command; switched off\n", now - t0);
    }

    loop::StepInput in;
    in.now_s = now;
    in.devices.controller_ok = controller.link_ok();
    in.devices.glove_ok = glove.link_ok();
    in.devices.laser_on = controller.link_ok() ? cs.laser : std::nullopt;
    in.devices.last_report_s = last_report_s;
    in.devices.pan = cs.pan.value_or(180);
    if (g) {
      in.frame = g->frame;
      ++frames;
      if (g->truth) scorer.OnFrame(*g->truth);
    }
    if (recording) recording->Step(in);
    const loop::StepOutput out = machine.Step(in);

    for (const loop::Command& c : out.commands) {
      if (c.kind == loop::Command::Kind::kLaser) controller.SetLaser(c.laser_on, MonotonicS());
      if (c.kind == loop::Command::Kind::kPan) controller.SetPan(c.pan);
    }
    for (const loop::LoopEvent& e : out.events) {
      nlohmann::json j = e.ToJson();
      j["t"] = e.time_s - t0;
      log.Write(j);
      if (e.kind == "verify") {
        ++verifications;
        verified += e.data.value("verified", false);
      }
      if (e.kind == "fault") {
        ++faults_logged;
        const std::string what = e.data.value("what", "");
        ++fault_kinds[what.substr(0, what.find(':'))];
        std::fprintf(stderr, "lintel: %.2f s  fault: %s (laser off, waiting)\n", now - t0, what.c_str());
      }
      if (e.kind == "state" && e.data.value("why", "") == "devices back")
        std::fprintf(stderr, "lintel: %.2f s  resumed: devices back\n", now - t0);
    }
    for (const loop::Command& c : out.commands) {
      if (c.kind != loop::Command::Kind::kGlove) continue;
      std::string why;
      const bool sent = glove.Play(c.pattern, MonotonicS(), &why);
      const double at = MonotonicS();
      const loop::Announcement& a = *out.announcement;
      const double latency = 1000 * (at - a.trigger_time_s - a.waited_s);
      if (!sent) {
        log.Write({{"t", at - t0}, {"event", "fault"}, {"what", "glove: " + why}});
        continue;
      }
      ++announcements;
      (a.centred ? centred_ms : latencies_ms).push_back(latency);
      if (a.waited_s > 0) glove_wait_ms.push_back(1000 * a.waited_s);
      scorer.OnAnnouncement(a);
      log.Write({{"t", at - t0}, {"event", "glove"}, {"doorway", a.doorway}, {"latency_ms", latency},
                 {"centred", a.centred}, {"glove_wait_ms", 1000 * a.waited_s}});
      std::printf("%7.2f s  %s  [%s; %.0f ms from frame %d to glove%s%s]%s\n", at - t0, a.Text().c_str(),
                  a.distance_class.c_str(), latency, a.trigger_frame, a.centred ? ", centred" : "",
                  a.waited_s > 0 ? (", after " + std::to_string(int(1000 * a.waited_s)) + " ms for the glove").c_str() : "",
                  simulated ? ("  truth: " + scorer.Describe(a)).c_str() : "");
      std::fflush(stdout);
    }
    log_packets(controller.log(), controller.log_serial(), &ctl_seen, "controller");
    log_packets(glove.log(), glove.log_serial(), &glv_seen, "glove");
  }
  // Whatever stopped the loop: the laser goes off first, and the controller confirms it (its
  // laser switches 30 ms after the command; a link that is down cannot confirm anything).
  controller.SetLaser(false, MonotonicS());
  for (const double until = MonotonicS() + 0.5; MonotonicS() < until;) {
    controller.Tick(MonotonicS(), 10);
    laser.Observe(MonotonicS(), controller.link_ok(), controller.state().laser);
    if (laser.known_off()) break;
  }
  const double end = MonotonicS();
  laser.Finish(end);
  log_packets(controller.log(), controller.log_serial(), &ctl_seen, "controller");
  const bool interrupted = InterruptRequested();
  const bool laser_off_at_end = laser.known_off();

  const double window = config.detector.loop.duty_window_s;
  const double max_duty = laser.duty_max(), on_total = laser.on_total_s(), laser_max_span_s = laser.longest_on_s();
  auto stats = [](const std::vector<double>& v) {
    return nlohmann::json{{"median", Percentile(v, 0.5)}, {"p95", Percentile(v, 0.95)}, {"max", Percentile(v, 1.0)}, {"n", v.size()}};
  };
  nlohmann::json summary = {
      {"source", source->Description()},
      {"seconds", end - t0},
      {"frames", frames},
      {"frames_dropped", grabber.dropped()},
      {"verifications", verifications},
      {"verified", verified},
      {"announcements", announcements},
      {"faults", faults_logged},
      {"latency_ms", stats(latencies_ms)},
      {"latency_centred_ms", stats(centred_ms)},
      {"glove_wait_ms", stats(glove_wait_ms)},
      {"laser", {{"duty_max", max_duty}, {"duty_limit", config.detector.loop.laser_duty_max}, {"on_share", (end > t0) ? on_total / (end - t0) : 0}, {"longest_on_s", laser_max_span_s}, {"off_at_end", laser_off_at_end}, {"uncommanded_on", controller.state().uncommanded_laser}}},
      {"garbage_bytes", controller.state().garbage_bytes},
      {"bad_packets", controller.state().bad_packets},
      {"interrupted", interrupted},
  };
  for (const auto& [k, n] : fault_kinds) summary["fault_kinds"][k] = n;
  std::printf("%.1f s, %d frames (%zu dropped), %d verifications (%d verified), %d announcements\n", end - t0, frames,
              grabber.dropped(), verifications, verified, announcements);
  std::printf("latency from frame to glove: median %.0f ms, p95 %.0f ms (%zu announcements); centred first: "
              "median %.0f ms, p95 %.0f ms (%zu)\n",
              Percentile(latencies_ms, 0.5), Percentile(latencies_ms, 0.95), latencies_ms.size(),
              Percentile(centred_ms, 0.5), Percentile(centred_ms, 0.95), centred_ms.size());
  if (!glove_wait_ms.empty())
    std::printf("announcements that waited for the glove's previous pattern: %zu, median %.0f ms, max %.0f ms\n",
                glove_wait_ms.size(), Percentile(glove_wait_ms, 0.5), Percentile(glove_wait_ms, 1.0));
  std::printf("laser duty cycle: at most %.1f%% over any %.0f s (limit %.0f%%), on %.1f%% of the run, longest %.2f s\n",
              100 * max_duty, window, 100 * config.detector.loop.laser_duty_max,
              100 * summary["laser"]["on_share"].get<double>(), laser_max_span_s);
  if (simulated) {
    const LoopScore s = scorer.Finish();
    summary["score"] = {{"doors_passed", s.doors_passed}, {"doors_announced", s.doors_announced},
                        {"recall", s.Recall()}, {"wrong_side", s.wrong_side},
                        {"trap_announcements", s.trap_announcements}, {"false_announcements", s.false_announcements},
                        {"duplicate_announcements", s.duplicate_announcements}, {"repeat_announcements", s.repeat_announcements},
                        {"doors_other_width", s.doors_other_width}, {"missed", s.missed}};
    std::printf("doorways passed within 3 m: %d, announced %d (%.1f%%), wrong side %d, duplicates %d, "
                "re-announced after a class change %d\n",
                s.doors_passed, s.doors_announced, 100 * s.Recall(), s.wrong_side, s.duplicate_announcements,
                s.repeat_announcements);
    std::printf("announcements of traps %d, of nothing %d%s\n", s.trap_announcements, s.false_announcements,
                s.doors_other_width ? (" (" + std::to_string(s.doors_other_width) + " doorways wider or narrower than verification accepts left out)").c_str() : "");
    for (const auto& m : s.missed) std::printf("  missed: %s\n", m.c_str());
  }
  if (!laser_off_at_end)
    std::fprintf(stderr, "lintel: the controller did not confirm the laser off at the end (%s); its own lease "
                 "switches it off %.0f ms after the last renewal if its firmware honours it\n",
                 controller.link_ok() ? "no report" : "link down", 1000 * config.devices.safety.laser_lease_s);
  log.Write({{"t", end - t0}, {"event", "summary"}, {"summary", summary}});
  // Every output is checked: a failed write exits 2 and names the file; the old one stays.
  bool written = true;
  std::string e;
  if (!log.Close(&e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (recording && !recording->Close(&e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (!o.summary_file.empty() && !WriteFileAtomically(o.summary_file, summary.dump(2) + "\n", &e)) {
    std::cerr << "lintel: " << e << "\n";
    written = false;
  }
  if (!written) return kExitCannotOpen;
  if (!laser_off_at_end) return kExitCheckFailed;
  return interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace lintel
