// `lintel --no-gui calibrate --capture --distance M --append FILE`: one calibration sample
// measured on the rig (laser pairs of a flat target through the controller), appended with its
// frames to a samples file that `calibrate --samples FILE` fits. On the chair: the config's
// camera and controller; on the bench: --source sim:calibration places the synthetic target at
// M and starts the simulated devices here (or uses --sim-link DIR), through the same path.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/removed_at_exit.h"
#include "calibration/laser_calibration.h"
#include "calibration/samples_file.h"
#include "core/devices/serial_lookup.h"
#include "core/protocol/controller_protocol.h"
#include "core/rig/frame_grabber.h"
#include "core/rig/recorded_pairs.h"
#include "core/rig/target_capture.h"
#include "core/sim/calibration_target.h"
#include "core/sim/device_server.h"
#include "core/sources/sim_source.h"
#include "core/util/file_lock.h"

namespace lintel {

namespace fs = std::filesystem;

namespace {

void PrintRows(const std::vector<loop::LaserPair>& pairs, const std::vector<TargetRow>& rows) {
  for (size_t i = 0; i < rows.size(); ++i) {
    const TargetRow& r = rows[i];
    if (r.error.empty())
      std::printf("pair %zu: row %.2f px over %d columns (%d-%d), laser on %.0f ms\n", i + 1, r.row,
                  r.columns, r.span.first, r.span.last, pairs[i].laser_on_ms);
    else
      std::printf("pair %zu: no row: %s\n", i + 1, r.error.c_str());
  }
}

// The sample from its pairs, appended with their frames; the file is unchanged on any failure.
int AppendSample(const CalibrateArgs& o, calibration::SamplesFile* file,
                 const std::vector<loop::LaserPair>& pairs, const std::vector<TargetRow>& rows,
                 const CombinedRow& combined, std::optional<double> sonar_m,
                 const std::string& source) {
  std::string error;
  const std::string sonar = loop::SonarDisagreement(o.distance_m, sonar_m);
  if (!sonar.empty()) std::cerr << "lintel: warning: " << sonar << "\n";

  calibration::StoredSample s;
  s.sample.distance_m = o.distance_m;
  s.sample.row = combined.row;
  s.sample.columns = combined.columns;
  s.sonar_m = sonar_m;
  s.source = source;
  for (const TargetRow& r : rows)
    if (r.error.empty()) {  // the columns the first valid pair measured
      s.span_first = r.span.first;
      s.span_last = r.span.last;
      break;
    }
  // Under a lock from here to the write: another capture may be appending to the same file,
  // so it is read again now, and the sample's number (and its frames' names) comes from it.
  FileLock lock(o.append_file, &error);
  if (!lock.held()) {
    std::cerr << "lintel: " << error << "; " << o.append_file << " is unchanged\n";
    return kExitCannotOpen;
  }
  auto now = calibration::LoadSamplesFile(o.append_file, true, &error);
  if (!now) {
    std::cerr << "lintel: " << error << "; nothing appended, the file is unchanged\n";
    return kExitCannotOpen;
  }
  *file = std::move(*now);
  if (auto problem = calibration::SampleProblem(s.sample, file->Plain())) {
    std::cerr << "lintel: sample refused: " << *problem << "; " << o.append_file
              << " is unchanged\n";
    return kExitCheckFailed;
  }
  std::vector<calibration::PairImages> frames;
  for (const loop::LaserPair& p : pairs) frames.push_back({p.off.image, p.on.image});
  if (!calibration::SavePairFrames(o.append_file, int(file->samples.size()) + 1, frames, &s,
                                   &error)) {
    std::cerr << "lintel: " << error << "; " << o.append_file << " is unchanged\n";
    return kExitCannotOpen;
  }
  for (size_t i = 0; i < rows.size() && i < s.pairs.size(); ++i) s.pairs[i].row = rows[i].row;
  file->samples.push_back(s);
  if (!calibration::SaveSamplesFile(o.append_file, *file, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  std::printf(
      "sample: %.3f m, row %.2f px (median of %d pairs), %d columns%s\n", o.distance_m,
      s.sample.row, combined.valid, s.sample.columns,
      sonar_m
          ? (", front sonar " + std::to_string(int(std::lround(*sonar_m * 100))) + " cm").c_str()
          : "");
  std::printf("appended to %s (%zu samples); frames in %s.frames/\n", o.append_file.c_str(),
              file->samples.size(), fs::path(o.append_file).filename().c_str());
  return kExitOk;
}

// A recording's laser pairs (the target stood at --distance while it was recorded).
int CaptureFromRecording(const CalibrateArgs& o, const Config& config,
                         calibration::SamplesFile* file) {
  std::string error;
  auto reader = loop::RecordingReader::Open(o.source, &error);
  if (!reader) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  std::vector<loop::LaserPair> pairs =
      loop::RecordedPairs(*reader, config.detector.loop.settle_ms, 1.0, &error);
  if (!error.empty())
    std::cerr << "lintel: " << o.source << ": " << error << " (the pairs before it are used)\n";
  if (o.capture_pairs_given && int(pairs.size()) > o.capture_pairs)
    pairs.resize(size_t(o.capture_pairs));
  std::optional<ColumnSpan> span;
  if (o.columns_first >= 0) span = ColumnSpan{o.columns_first, o.columns_last};
  std::vector<TargetRow> rows;
  for (const loop::LaserPair& p : pairs)
    rows.push_back(
        MeasureTargetRow(ExtractStripe(p.on.image, p.off.image, config.detector.stripe), span));
  std::printf("lintel calibrate: %zu laser pairs in %s, the target at %.3f m\n", pairs.size(),
              o.source.c_str(), o.distance_m);
  PrintRows(pairs, rows);
  const CombinedRow combined = CombinePairRows(rows);
  if (!combined.error.empty()) {
    std::cerr << "lintel: no sample: "
              << (pairs.empty() ? "the recording has no laser pairs" : combined.error) << "; "
              << o.append_file << " is unchanged\n";
    return kExitCheckFailed;
  }
  return AppendSample(o, file, pairs, rows, combined, std::nullopt, o.source);
}

// The capture's devices and camera: the simulated ones (started here, removed at the end, in
// the reverse order of these members), or the config's controller and camera.
struct CaptureRig {
  RemovedAtExit sim_dir;
  std::unique_ptr<sim::DeviceServer> server;
  std::string controller_port;
  std::unique_ptr<FrameSource> source;
};

int OpenCaptureRig(const CalibrateArgs& o, const Config& config, const std::string& spec,
                   bool sim_target, CaptureRig* rig) {
  std::string error, link_dir = o.sim.sim_link;
  // Devices: the simulated ones (started here, removed at the end), or the config's controller.
  const sim::Scene target =
      sim::CalibrationTargetScene(o.distance_m, o.sim.sim_seed ? o.sim.sim_seed : 1);
  if (sim_target && link_dir.empty()) {
    link_dir =
        (fs::temp_directory_path() / ("lintel-calibrate-" + std::to_string(::getpid()))).string();
    fs::remove_all(link_dir);
    rig->sim_dir.dir = link_dir;
    rig->server = sim::DeviceServer::Start({link_dir, target, {}, ""}, &error);
    if (!rig->server) {
      std::cerr << "lintel: simulated devices: " << error << "\n";
      return kExitCannotOpen;
    }
  }
  if (!link_dir.empty()) {
    rig->controller_port = link_dir + "/controller";
  } else if (config.devices.controller) {
    rig->controller_port = config.devices.controller->port;
  } else {
    std::cerr
        << "lintel: calibrate --capture needs the controller: devices.controller in the config\n";
    return kExitUsage;
  }
  if (sim_target) {
    auto sim = std::make_unique<SimSource>(target, o.sim);
    if (!sim->AttachLink(link_dir, &error)) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
    rig->source = std::move(sim);
  } else {
    SourceOptions options = o.sim;
    options.camera.lock_exposure = true;  // two frames that differ only by the laser
    rig->source = OpenSourceSaying(spec, options, config);
    if (!rig->source) return kExitCannotOpen;
  }
  return kExitOk;
}

// The pose the laser model assumes: facing ahead and level, as the controller reports it; with
// --centre the unit is driven there first (the user's consent), else a pose left from manual
// driving refuses the sample (said) instead of spoiling the fit.
bool FacingAheadAndLevel(devices::Controller& controller, bool centre,
                         const std::string& append_file) {
  auto wait_for = [&](double seconds, const std::function<bool()>& done) {
    for (const double until = loop::MonotonicS() + seconds; loop::MonotonicS() < until && !done();)
      controller.Tick(loop::MonotonicS(), 10);
  };
  const auto& s = controller.state();
  wait_for(2, [&] { return s.pan && s.tilt; });
  if (centre && !loop::PoseProblem(s).empty()) {
    controller.SetPan(protocol::kPanCentre);
    controller.SetTilt(protocol::kTiltCentre);
    wait_for(5, [&] { return loop::PoseProblem(s).empty(); });
  }
  const std::string pose = loop::PoseProblem(s);
  if (pose.empty()) return true;
  std::cerr << "lintel: no sample: " << pose << " (--centre drives it there); " << append_file
            << " is unchanged\n";
  return false;
}

}  // namespace

int RunCalibrateCapture(const CalibrateArgs& o, const Config& config) {
  std::string error;
  // The file first: a samples file that cannot be read is never replaced by a new one.
  auto file = calibration::LoadSamplesFile(o.append_file, true, &error);
  if (!file) {
    std::cerr << "lintel: " << error << "; nothing captured, the file is unchanged\n";
    return kExitCannotOpen;
  }
  if (o.source_given && fs::path(o.source).extension() == ".rec")
    return CaptureFromRecording(o, config, &*file);
  std::string spec = o.source;
  if (!o.source_given) {
    if (!config.devices.camera) {
      std::cerr << "lintel: calibrate --capture needs a camera: devices.camera in the config, or "
                   "--source "
                   "(v4l2:/dev/video0, or sim:calibration for the synthetic target)\n";
      return kExitUsage;
    }
    spec = "v4l2:" + config.devices.camera->device;
  }
  const bool sim_target = spec == sim::kCalibrationSourceSpec;
  if (spec.rfind("sim:", 0) == 0 && !sim_target && o.sim.sim_link.empty()) {
    std::cerr << "lintel: calibrate --capture on " << spec
              << " needs --sim-link DIR (its simulated devices); "
                 "sim:calibration starts its own\n";
    return kExitUsage;
  }

  CaptureRig rig;
  if (const int code = OpenCaptureRig(o, config, spec, sim_target, &rig); code != kExitOk)
    return code;
  const std::string& controller_port = rig.controller_port;
  std::unique_ptr<FrameSource>& source = rig.source;
  const std::unique_ptr<sim::DeviceServer>& server = rig.server;
  const auto path = devices::ResolveSerialPort(controller_port, &error);
  devices::Controller controller(path ? devices::OpenSerial(*path, &error) : nullptr,
                                 config.devices.safety);
  if (!controller.link_ok()) {
    std::cerr << "lintel: controller " << controller_port << ": " << error << "\n";
    return kExitCannotOpen;
  }

  if (!FacingAheadAndLevel(controller, o.centre, o.append_file)) return kExitCheckFailed;

  loop::TargetCaptureOptions options;
  options.pairs = o.capture_pairs;
  if (o.columns_first >= 0) options.span = ColumnSpan{o.columns_first, o.columns_last};
  options.stripe = config.detector.stripe;
  options.taker = loop::PairTakerOptions::FromLoop(config.detector.loop);
  loop::FrameGrabber grabber(source.get(), true);
  InstallInterruptHandlers();
  grabber.Start();
  std::printf(
      "lintel calibrate: %d laser pairs of the target at %.3f m, camera %s, controller %s%s\n",
      options.pairs, o.distance_m, source->Description().c_str(), controller_port.c_str(),
      server ? " (simulated)" : "");
  std::fflush(stdout);
  const loop::TargetCapture c =
      loop::CaptureTarget(grabber, controller, options, [] { return InterruptRequested(); });
  PrintRows(c.pairs, c.rows);
  if (!c.laser_off_at_end)
    std::cerr << "lintel: the controller did not confirm the laser off at the end; its lease "
                 "switches it off "
              << int(1000 * config.devices.safety.laser_lease_s) << " ms after the last renewal\n";
  if (!c.error.empty()) {
    std::cerr << "lintel: no sample: " << c.error << "; " << o.append_file << " is unchanged\n";
    return InterruptRequested() ? kExitInterrupted : kExitCheckFailed;
  }
  return AppendSample(o, &*file, c.pairs, c.rows, c.combined, c.sonar_m, source->Description());
}

}  // namespace lintel
