// The camera on its own thread, so that waiting for a frame never delays the controller's
// interlocks: the newest frame waits in a one-slot mailbox (older ones are dropped and
// counted). A sim: source is paced in real time: frame N is rendered at t0 + N / fps, from
// the world as it is then (pan, tilt and laser from the simulated controller).
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/loop/doorway_loop.h"
#include "core/sim/truth.h"
#include "core/sources/frame_source.h"

namespace lintel {
class SimSource;
}

namespace lintel::loop {

double MonotonicS();  // CLOCK_MONOTONIC seconds: the clock of V4L2 timestamps too

struct Grabbed {
  CameraFrame frame;
  std::optional<sim::FrameTruth> truth;  // sim: sources
};

class FrameGrabber {
 public:
  // `repeat`: a sim: path starts again at its end (a new approach), for long runs.
  FrameGrabber(FrameSource* source, bool repeat);
  ~FrameGrabber();
  void Start();
  // The newest frame not yet taken, waiting up to timeout_ms.
  std::optional<Grabbed> Take(int timeout_ms);
  bool ended() const;
  std::string error() const;  // the last read error ("" none)
  size_t dropped() const;
  // Fault injection: no frames come until `until_s` (MonotonicS), as a stalled camera.
  void StallUntil(double until_s);

 private:
  void Run();
  FrameSource* source_;
  SimSource* sim_;
  bool repeat_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::optional<Grabbed> slot_;
  bool stop_ = false, ended_ = false;
  std::string error_;
  size_t dropped_ = 0;
  double stall_until_ = 0;
  std::thread thread_;
};

}  // namespace lintel::loop
