#include "core/rig/target_capture.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/protocol/controller_protocol.h"

namespace lintel::loop {

std::optional<double> FrontSonarM(const devices::ControllerState& state) {
  const std::optional<int>& cm = state.sonar_cm[0];  // bearing 0: straight ahead
  if (!cm || *cm <= 0 || *cm >= protocol::kSonarNoEcho) return std::nullopt;
  return *cm / 100.0;
}

std::string SonarDisagreement(double typed_m, std::optional<double> sonar_m) {
  if (!sonar_m) return "";
  if (std::abs(*sonar_m - typed_m) <= 0.10 * typed_m) return "";
  char buf[200];
  std::snprintf(
      buf, sizeof buf,
      "the front sonar reads %.2f m, the typed distance is %.2f m (%.0f%% apart): check the tape "
      "and that the target faces the chair",
      *sonar_m, typed_m, 100 * std::abs(*sonar_m - typed_m) / typed_m);
  return buf;
}

std::string PoseProblem(const devices::ControllerState& state, int tolerance_deg) {
  const int pan = protocol::kPanCentre, tilt = protocol::kTiltCentre;
  if (!state.pan || !state.tilt)
    return "the controller has not reported its pan and tilt: a sample needs the unit facing "
           "ahead and level (pan " +
           std::to_string(pan) + ", tilt " + std::to_string(tilt) + " deg)";
  if (std::abs(*state.pan - pan) <= tolerance_deg && std::abs(*state.tilt - tilt) <= tolerance_deg)
    return {};
  return "the pan/tilt unit is at pan " + std::to_string(*state.pan) + ", tilt " +
         std::to_string(*state.tilt) + " deg, and the laser model assumes it facing ahead and " +
         "level (pan " + std::to_string(pan) + ", tilt " + std::to_string(tilt) +
         "): centre it first";
}

TargetCapture CaptureTarget(FrameGrabber& grabber, devices::Controller& controller,
                            const TargetCaptureOptions& options,
                            const std::function<bool()>& stop) {
  TargetCapture out;
  PairTaker taker(options.taker);
  taker.Request(options.pairs);
  const double t0 = MonotonicS();
  ControllerView devices(controller, t0);
  while (taker.busy()) {
    std::optional<Grabbed> g = grabber.Take(5);
    const double now = MonotonicS();
    controller.Tick(now, 0);
    const DeviceView view = devices.Update(controller, now);
    PairTick tick;
    if ((stop && stop()) || now - t0 > options.timeout_s || (!g && grabber.ended())) {
      const std::string why = grabber.error();
      // What the devices were doing when the time ran out says more than the time: a laser
      // the controller keeps reporting on (a stuck driver, a forged command) above all.
      const std::string doing = view.laser_on == std::optional<bool>(true)
                                    ? " (the controller still reports the laser on: " +
                                          std::to_string(controller.state().uncommanded_laser) +
                                          " uncommanded reports switched off)"
                                : !view.controller_ok ? " (the controller's link is down)"
                                                      : "";
      out.error = stop && stop() ? "interrupted"
                  : !g && grabber.ended()
                      ? (why.empty() ? "the camera's source ended" : "the camera stopped: " + why)
                      : "timed out after " + std::to_string(int(options.timeout_s)) + " s" + doing;
      tick = taker.Stop(now);
    } else {
      std::optional<CameraFrame> frame;
      if (g) frame = std::move(g->frame);
      tick = taker.Step(now, frame, view);
    }
    if (tick.laser) controller.SetLaser(*tick.laser, now);
    if (!tick.failure.empty()) out.error = tick.failure;
    if (tick.pair) {
      out.rows.push_back(MeasureTargetRow(
          ExtractStripe(tick.pair->on.image, tick.pair->off.image, options.stripe), options.span));
      out.pairs.push_back(std::move(*tick.pair));
    }
  }
  out.sonar_m = FrontSonarM(controller.state());
  // The laser off, and the controller's word that it is.
  controller.SetLaser(false, MonotonicS());
  for (const double until = MonotonicS() + 0.5; MonotonicS() < until;) {
    controller.Tick(MonotonicS(), 10);
    if (controller.link_ok() && controller.state().laser == std::optional<bool>(false)) break;
  }
  out.laser_off_at_end =
      controller.link_ok() && controller.state().laser == std::optional<bool>(false);
  out.seconds = MonotonicS() - t0;
  if (out.error.empty()) {
    out.combined = CombinePairRows(out.rows);
    out.error = out.combined.error;
  }
  return out;
}

}  // namespace lintel::loop
