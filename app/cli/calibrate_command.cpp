// `lintel --no-gui calibrate`: fit the laser model from samples (a file, or captured from the
// synthetic world), print the report, and save the calibration into a config only when it
// passes its gates.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/commands.h"
#include "calibration/laser_calibration.h"
#include "calibration/samples_file.h"
#include "core/laser/laser_frame.h"
#include "core/simlab/sim_capture.h"
#include "core/util/atomic_file.h"
#include "core/util/json_read.h"

namespace lintel {
namespace {

using nlohmann::json;

}  // namespace

std::optional<LaserCalibration> SimCalibration(const DetectorParams& params, std::string* report) {
  std::vector<LaserCalibration::Sample> samples;
  unsigned seed = 100;
  for (double d : kSimCalibrationDistances) {
    std::string error;
    const auto s = CaptureSimSample(d, seed++, params.stripe, &error);
    if (s && !calibration::SampleProblem(*s, samples)) samples.push_back(*s);
  }
  calibration::Options options;
  options.initial = SimTrueModel();
  options.initial.theta = 0;  // start from the nominal mount, not the truth
  options.initial.fy = options.initial.fx * 1.05;
  const calibration::Report r = calibration::Calibrate(samples, options);
  if (report) *report = r.Text();
  if (!r.accepted) return std::nullopt;
  return r.calibration;
}

std::optional<LaserCalibration> ConfigOrSimCalibration(const Config& config) {
  if (config.calibration) return config.calibration;
  std::string report;
  auto c = SimCalibration(config.detector, &report);
  if (!c) std::cerr << "lintel: the synthetic calibration failed its gates:\n" << report;
  return c;
}

int RunCalibrate(const CalibrateArgs& o, const Config& config) {
  std::vector<LaserCalibration::Sample> samples;
  std::string error;
  if (o.capture) return RunCalibrateCapture(o, config);
  if (!o.samples_file.empty()) {
    auto loaded = calibration::LoadSamplesFile(o.samples_file, false, &error);
    if (!loaded) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
    samples = loaded->Plain();
  } else {
    unsigned seed = o.sim.sim_seed ? o.sim.sim_seed : 100;
    for (double d : o.sim_distances) {
      auto s = CaptureSimSample(d, seed++, config.detector.stripe, &error);
      if (!s) {
        std::cerr << "lintel: sample at " << d << " m: " << error << "\n";
        continue;
      }
      samples.push_back(*s);
    }
  }
  // Bad samples are named and left out; they never reach the fit.
  std::vector<LaserCalibration::Sample> good;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (auto problem = calibration::SampleProblem(samples[i], good)) {
      std::printf("sample %zu (%.3f m) left out: %s\n", i + 1, samples[i].distance_m,
                  problem->c_str());  // numbered from 1, as the samples file's reader names them
      continue;
    }
    good.push_back(samples[i]);
  }
  if (!o.out.empty()) {  // the samples file `calibrate --samples` reads
    calibration::SamplesFile file;
    for (const auto& s : good) file.samples.push_back({s, {}, {}, {}, {}, {}});
    if (!calibration::SaveSamplesFile(o.out, file, &error)) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
  }
  calibration::Options options;
  options.initial = config.calibration ? config.calibration->model : SimTrueModel();
  if (!config.calibration) options.initial.theta = 0;
  const calibration::Report r = calibration::Calibrate(good, options);
  std::fputs(r.Text().c_str(), stdout);
  if (!o.save_calibration.empty()) {
    if (!r.accepted) {
      std::printf("calibration not saved: it did not pass its gates; %s is unchanged\n",
                  o.save_calibration.c_str());
      return kExitCheckFailed;
    }
    // Into the file as it is (its devices, tuned parameters and glove patterns kept); a new
    // file starts from the configuration in use. A file that does not load is not replaced.
    Config out = config;
    std::error_code ec;
    if (std::filesystem::exists(o.save_calibration, ec)) {
      ConfigLoad existing = LoadConfigFile(o.save_calibration, Config{});
      if (!existing.config) {
        for (const std::string& e : existing.errors) std::cerr << "lintel: " << e << "\n";
        std::cerr << "lintel: " << o.save_calibration
                  << ": cannot merge the calibration into it; it is unchanged\n";
        return kExitCannotOpen;
      }
      out = *existing.config;
    }
    out.calibration = r.calibration;
    if (!SaveConfigFile(o.save_calibration, out, &error)) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
    std::printf("saved into %s (its calibration replaced, the rest kept)\n",
                o.save_calibration.c_str());
  }
  return r.accepted ? kExitOk : kExitCheckFailed;
}

}  // namespace lintel
