// Laser pairs from the rig for the bench: the camera on its own thread (the loop's
// FrameGrabber) and the controller through the DeviceHub, with the loop's PairTaker deciding
// when the laser goes on and off. Runs on the GUI thread from a 5 ms timer; the laser goes off
// when pairs stop, on any device fault and on an emergency stop.
#pragma once

#include <QObject>
#include <QPointer>
#include <QTimer>
#include <deque>
#include <memory>
#include <optional>

#include "core/rig/frame_grabber.h"
#include "core/rig/pair_taker.h"
#include "core/sources/frame_source.h"

namespace lintel {

class DeviceHub;

class RigPairs : public QObject {
  Q_OBJECT
 public:
  RigPairs(DeviceHub* hub, QObject* parent = nullptr);
  ~RigPairs() override;  // laser off

  // Takes `pairs` pairs (0: one after another until Stop) from `camera`, which it now owns.
  // False with *error when the controller is not connected or is stopped.
  bool Start(std::unique_ptr<FrameSource> camera, int pairs, const loop::PairTakerOptions& options,
             QString* error);
  void Stop();  // laser off, camera closed
  bool active() const { return active_; }
  int pairs_taken() const { return taker_ ? taker_->pairs_taken() : 0; }
  double duty() const;
  double pair_rate_hz() const;  // over the last ten pairs

 signals:
  void pairTaken(std::shared_ptr<const loop::LaserPair> pair);
  void failed(const QString& why);  // the request ended without its pairs; laser off
  void finished();                  // every pair asked for was taken

 private:
  void Tick();
  QPointer<DeviceHub> hub_;  // owned by the devices window
  std::unique_ptr<FrameSource> camera_;
  std::unique_ptr<loop::FrameGrabber> grabber_;
  std::unique_ptr<loop::PairTaker> taker_;
  QTimer timer_;
  bool active_ = false;
  std::optional<loop::ControllerView> devices_;
  std::deque<double> pair_times_;
};

}  // namespace lintel
