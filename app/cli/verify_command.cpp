// `lintel --no-gui verify --source sim:SCENE`: the laser verification on every frame of a
// synthetic scene, for the detector's candidates and for the ground truth's doorways and
// traps: false verifications (must be zero), doorways within 3 m verified, width error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "core/detect/coverage_match.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/laser/laser_frame.h"
#include "core/sources/sim_source.h"

namespace lintel {

namespace {

// What the run counts, frame after frame.
struct VerifyTally {
  int near_doors = 0, near_verified = 0, candidates = 0, cand_verified = 0, cand_false = 0;
  int trap_views = 0, trap_verified = 0, out_of_range_width = 0;
  double width_err_sum = 0, width_err_max = 0;
  int within_3cm = 0;
  std::map<std::string, int> reasons;
  std::vector<std::string> failures;
};

// A doorway within 3 m, measured with the pan unit turned to it as the Verify step does.
void VerifyNearDoor(SimSource& source, int f, const sim::FrameTruth& truth,
                    const sim::ObjectTruth& t, const LaserCalibration& cal, const Config& config,
                    bool verbose, VerifyTally* n) {
  ++n->near_doors;
  sim::FrameTruth centred;
  const double pan = std::clamp(t.bearing_deg, -60.0, 60.0);
  const cv::Mat c_off = source.RenderFrame(f, false, pan, 0, &centred);
  const cv::Mat c_on = source.RenderFrame(f, true, pan, 0, nullptr);
  const LaserFrame c_laser = AnalyseLaser(c_on, c_off, cal.model, config.detector);
  const sim::ObjectTruth& ct = centred.objects[size_t(&t - truth.objects.data())];
  if (ct.visible_fraction < 0.8) {  // hidden behind something, even when centred
    --n->near_doors;
    return;
  }
  const Verification v =
      VerifyOpening(c_laser.range, c_laser.walls, ct.bbox.x, ct.bbox.x + ct.bbox.width,
                    config.detector.verify, cal.model);
  if (v.verified) {
    ++n->near_verified;
    const double e = std::abs(v.width_m - t.width_m);
    n->width_err_sum += e;
    n->width_err_max = std::max(n->width_err_max, e);
    n->within_3cm += e <= 0.03;
    if (e > 0.03 && verbose)
      n->failures.push_back("frame " + std::to_string(f) + ": " + t.label + " width " +
                            std::to_string(v.width_m).substr(0, 5) + " m, true " +
                            std::to_string(t.width_m).substr(0, 5) + " m");
  } else {
    ++n->reasons[OutcomeName(v.outcome)];
    if (n->failures.size() < 40)
      n->failures.push_back("frame " + std::to_string(f) + ": " + t.label + " at " +
                            std::to_string(t.distance_m).substr(0, 4) +
                            " m not verified: " + v.reason);
  }
}

// The world's traps (none may be verified) and doorways (each near one should be).
void VerifyTruth(SimSource& source, int f, const sim::FrameTruth& truth, const LaserFrame& laser,
                 const LaserCalibration& cal, const Config& config, bool verbose, VerifyTally* n) {
  for (const sim::ObjectTruth& t : truth.objects) {
    if (!t.Seen() && t.kind != sim::ObjectKind::kDoor) continue;
    if (t.kind == sim::ObjectKind::kTrap) {
      ++n->trap_views;
      const cv::Rect2d& b = t.bbox;
      const Verification v = VerifyOpening(laser.range, laser.walls, b.x, b.x + b.width,
                                           config.detector.verify, cal.model);
      if (v.verified) {
        ++n->trap_verified;
        n->failures.push_back("frame " + std::to_string(f) + ": " + t.label +
                              " VERIFIED: " + v.reason);
      }
      continue;
    }
    // Doorways within 3 m that the pan/tilt unit can turn to (it pans +-60 degrees).
    if (t.kind != sim::ObjectKind::kDoor || t.distance_m > 3.0 || std::abs(t.bearing_deg) > 60)
      continue;
    const bool in_range = t.width_m >= config.detector.verify.min_width &&
                          t.width_m <= config.detector.verify.max_width;
    if (!in_range) {
      ++n->out_of_range_width;
      continue;
    }
    VerifyNearDoor(source, f, truth, t, cal, config, verbose, n);
  }
}

// The detector's candidates: none that is not a doorway may be verified.
void VerifyCandidates(const cv::Mat& off, int f, const sim::FrameTruth& truth,
                      const LaserFrame& laser, const LaserCalibration& cal, const Config& config,
                      VerifyTally* n) {
  const FrameResult result = DetectDoorways(off, config.detector);
  for (const cv::Rect2f& box : DoorBoxesInSource(result, {})) {
    ++n->candidates;
    const cv::Rect2d b(box);  // in double, as the truth's boxes
    const Verification v = VerifyOpening(laser.range, laser.walls, b.x, b.x + b.width,
                                         config.detector.verify, cal.model);
    if (!v.verified) continue;
    ++n->cand_verified;
    bool door = false;
    for (const sim::ObjectTruth& t : truth.objects)
      // On a doorway at all (a loose box still measures the real opening it covers).
      door |= t.kind == sim::ObjectKind::kDoor && t.Seen() && IoU(box, cv::Rect2f(t.bbox)) >= 0.1;
    if (!door) {
      ++n->cand_false;
      n->failures.push_back("frame " + std::to_string(f) +
                            ": a candidate that is not a doorway was VERIFIED: " + v.reason);
    }
  }
}

void PrintTally(const std::string& description, int total, const VerifyTally& n) {
  std::printf("%s: %d frames\n", description.c_str(), total);
  std::printf(
      "doorways within 3 m (in view, width in range): %d, verified %d (%.1f%%), width error mean "
      "%.1f mm, max %.1f mm\n",
      n.near_doors, n.near_verified, n.near_doors ? 100.0 * n.near_verified / n.near_doors : 0.0,
      n.near_verified ? 1000 * n.width_err_sum / n.near_verified : 0.0, 1000 * n.width_err_max);
  std::printf("  widths within 3 cm: %d of %d verified\n", n.within_3cm, n.near_verified);
  if (n.out_of_range_width)
    std::printf(
        "  (%d views of doorways wider or narrower than verify.min_width..max_width left out)\n",
        n.out_of_range_width);
  std::printf("trap views %d, traps verified %d\n", n.trap_views, n.trap_verified);
  std::printf("detector candidates %d, verified %d, of which not a doorway %d\n", n.candidates,
              n.cand_verified, n.cand_false);
  for (const auto& [reason, count] : n.reasons)
    std::printf("  not verified %4d x: %s\n", count, reason.c_str());
  for (const std::string& f : n.failures) std::printf("  %s\n", f.c_str());
}

}  // namespace

int RunVerify(const VerifyArgs& o, const Config& config) {
  std::string error;
  auto source = OpenSimSource(o.source, o.sim, &error);
  if (!source) {
    std::cerr << "lintel: " << (o.source.rfind("sim:", 0) ? "verify needs a sim: source" : error)
              << "\n";
    return kExitCannotOpen;
  }
  const auto calibration = ConfigOrSimCalibration(config);
  if (!calibration) return kExitCheckFailed;
  const LaserCalibration& cal = *calibration;
  if (!config.calibration)
    std::printf(
        "no calibration in the config: calibrated on the synthetic target (RMS %.3f px, LOO %.1f "
        "mm)\n",
        cal.rms_px, cal.loo_rms_mm);
  const int total =
      o.max_frames >= 0 ? std::min(o.max_frames, source->FrameCount()) : source->FrameCount();
  Progress progress(total, !o.quiet);
  VerifyTally n;
  for (int f = 0; f < total; ++f) {
    sim::FrameTruth truth;
    const cv::Mat off = source->RenderFrame(f, false, &truth);
    const cv::Mat on = source->RenderFrame(f, true, nullptr);
    const LaserFrame laser = AnalyseLaser(on, off, cal.model, config.detector);
    VerifyTruth(*source, f, truth, laser, cal, config, o.verbose, &n);
    VerifyCandidates(off, f, truth, laser, cal, config, &n);
    progress.Update(f + 1);
  }
  progress.Finish(total);
  PrintTally(source->Description(), total, n);
  return n.trap_verified || n.cand_false ? kExitCheckFailed : kExitOk;
}

}  // namespace lintel
