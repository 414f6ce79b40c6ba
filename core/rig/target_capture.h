// One calibration sample measured on the rig, for the headless runner: N laser pairs of a flat
// target taken through the controller (PairTaker: the loop's rules, the duty limit and the
// interlocks), the stripe's row on the target in each, their median, and the front sonar's
// range as a check on the typed distance. Blocks until done, failed, or `stop` says so; the
// laser is off when it returns (confirmed by the controller when the link allows).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/devices/controller.h"
#include "core/laser/target_row.h"
#include "core/rig/frame_grabber.h"
#include "core/rig/pair_taker.h"

namespace lintel::loop {

// What is wrong with the pan/tilt unit's pose for a calibration sample: the laser model assumes
// the unit facing ahead (pan 180) and level (tilt 90), as the controller reports it, within
// `tolerance_deg`. "" when it is; otherwise the reported pose and what to do.
std::string PoseProblem(const devices::ControllerState& state, int tolerance_deg = 1);

struct TargetCaptureOptions {
  int pairs = 5;
  std::optional<ColumnSpan> span;  // the target's columns; default the widest flat run
  StripeParams stripe;
  PairTakerOptions taker;
  double timeout_s = 30;  // for all the pairs (the duty cycle may make them wait)
};

struct TargetCapture {
  std::vector<LaserPair> pairs;
  std::vector<TargetRow> rows;  // per pair
  CombinedRow combined;
  std::optional<double> sonar_m;  // the front sonar (m), when it had an echo
  std::string error;              // empty: a sample
  bool laser_off_at_end = false;  // the controller reported it off at the end
  double seconds = 0;
};

// The front sonar's range (m), or nullopt without an echo or report.
std::optional<double> FrontSonarM(const devices::ControllerState& state);

// "" when the sonar agrees with the typed distance within 10 %, else a warning.
std::string SonarDisagreement(double typed_m, std::optional<double> sonar_m);

TargetCapture CaptureTarget(FrameGrabber& grabber, devices::Controller& controller,
                            const TargetCaptureOptions& options, const std::function<bool()>& stop);

}  // namespace lintel::loop
