// The simulated main controller and glove on pseudo-terminals: the host opens
// DIR/controller and DIR/glove (symlinks to /dev/pts/N) exactly as it opens real serial
// devices. The controller's pan/tilt and laser go to DIR/link.bin for the simulated camera;
// the chair's pose comes back from it for the sonars.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/protocol/glove_protocol.h"
#include "core/sim/controller_sim.h"
#include "core/sim/link.h"
#include "core/sim/sim_fault.h"
#include "core/sim/world.h"

namespace lintel::sim {

struct DeviceServerOptions {
  std::string dir;  // where the symlinks and the link live
  Scene scene;      // the world the sonars see
  ControllerSimParams controller;
  std::string glove_log;  // JSON lines of every pattern received ("" = none)
};

struct ReceivedPattern {
  double time_s = 0;  // since the server started
  protocol::GlovePattern pattern;
};

class DeviceServer {
 public:
  static std::unique_ptr<DeviceServer> Start(const DeviceServerOptions& options,
                                             std::string* error);
  ~DeviceServer();  // stops, closes the ptys, removes the symlinks
  DeviceServer(const DeviceServer&) = delete;
  DeviceServer& operator=(const DeviceServer&) = delete;

  const std::string& controller_path() const { return controller_link_; }  // DIR/controller
  const std::string& glove_path() const { return glove_link_; }
  const std::string& controller_pty() const { return controller_pty_; }  // /dev/pts/N
  const std::string& glove_pty() const { return glove_pty_; }
  std::string link_dir() const { return options_.dir; }

  // Like pulling the USB cable: the controller's pty disappears (its symlink too), and
  // Replug() creates a new one behind the same symlink.
  void Unplug();
  bool Replug(std::string* error);

  // Line noise towards the host: raw bytes written on the controller's line between its
  // reports, as a loose connector or a second program on the port would.
  void InjectTowardsHost(const std::vector<uint8_t>& bytes);
  // Bytes the controller receives as if from its line: a forged or bit-flipped command.
  void InjectTowardsController(const std::vector<uint8_t>& bytes);
  // The world the sonars see from now on (a calibration target placed at the typed distance).
  void SetScene(const Scene& scene);
  const Scene& scene() const { return options_.scene; }
  // A laser that gives no light (for verification timeouts); false restores it.
  void SetLaserDead(bool dead);
  // A scheduled fault of the simulated devices (sim_fault.h) begins, or ends after its
  // duration: an unplug is plugged back, a dead laser lights again; noise and a forged "laser
  // on" are one-off and have no end. kStall is the camera's (the frame grabber's), not the
  // devices': nothing here. EndFault is false with *error when the end could not be applied.
  void BeginFault(SimFaultKind kind);
  bool EndFault(SimFaultKind kind, std::string* error);
  double LeaseS() const;  // the lease the simulated controller holds

  std::vector<ReceivedPattern> Patterns() const;
  LinkRig Rig() const;
  // When the simulated laser was actually lit (server seconds, on..off; off < 0 while on), to
  // the switch, the lease's expiry or the watchdog's reset.
  std::vector<std::pair<double, double>> LaserSpans() const;
  size_t garbage_bytes() const;
  // What stopped the server's thread ("" while it runs): after it the devices are silent, as
  // a controller that hung, and the host's watchdog takes over.
  std::string failure() const;

 private:
  explicit DeviceServer(const DeviceServerOptions& options);
  void Loop();
  void PublishRig();  // (mu_ held)

  struct Pty {
    int master = -1, held_slave = -1;
    std::string name;
  };
  static bool OpenPty(Pty* pty, const std::string& link, std::string* error);
  static void ClosePty(Pty* pty);

  DeviceServerOptions options_;
  World world_;
  std::unique_ptr<Link> link_;
  mutable std::mutex mu_;
  ControllerSim controller_;
  protocol::GloveDecoder glove_;
  std::vector<ReceivedPattern> patterns_;
  Pty ctl_, glv_;
  std::string controller_link_, glove_link_, controller_pty_, glove_pty_;
  int wake_[2] = {-1, -1};
  bool stop_ = false;
  std::string failure_;
  double t0_ = 0;
  std::thread thread_;
};

}  // namespace lintel::sim
