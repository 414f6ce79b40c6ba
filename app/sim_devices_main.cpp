// lintel-sim-devices: the simulated main controller and glove on pseudo-terminals, for the
// app (or a test) to connect to exactly as to real hardware.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"

namespace {

const char* kUsage = R"(usage: lintel-sim-devices [--scene NAME|FILE] [--dir DIR] [--glove-log FILE]
                          [--slew DEG_PER_S] [--laser-delay-ms MS]

Creates DIR/controller and DIR/glove (symlinks to pseudo-terminals) speaking the Lintel
controller and glove protocols, and DIR/link.bin, through which the simulated camera
(lintel --source sim:SCENE --sim-link DIR) sees the pan/tilt and laser. Runs until SIGINT or
SIGTERM. Defaults: --scene corridor --dir /tmp/lintel-sim --slew 90 --laser-delay-ms 30.
)";

}  // namespace

int main(int argc, char** argv) {
  std::string scene = "corridor", dir = "/tmp/lintel-sim", glove_log;
  lintel::sim::ControllerSimParams params;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::cerr << "lintel-sim-devices: " << a << " needs a value\n";
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--scene")
      scene = value();
    else if (a == "--dir")
      dir = value();
    else if (a == "--glove-log")
      glove_log = value();
    else if (a == "--slew")
      params.slew_deg_s = std::atof(value());
    else if (a == "--laser-delay-ms")
      params.laser_delay_s = std::atof(value()) / 1000.0;
    else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else {
      std::cerr << "lintel-sim-devices: unknown argument '" << a << "'\n" << kUsage;
      return 1;
    }
  }
  if (!(params.slew_deg_s > 0) || params.laser_delay_s < 0) {
    std::cerr << "lintel-sim-devices: --slew must be > 0 and --laser-delay-ms >= 0\n";
    return 1;
  }
  const lintel::sim::SceneLoad load = lintel::sim::ResolveScene(scene);
  if (!load.scene) {
    for (const std::string& e : load.errors) std::cerr << "lintel-sim-devices: " << e << "\n";
    return 1;
  }
  // Block the stop signals before any thread starts, then wait for one here.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  std::string error;
  auto server = lintel::sim::DeviceServer::Start({dir, *load.scene, params, glove_log}, &error);
  if (!server) {
    std::cerr << "lintel-sim-devices: " << error << "\n";
    return 2;
  }
  std::printf("controller: %s -> %s\n", server->controller_path().c_str(),
              server->controller_pty().c_str());
  std::printf("glove:      %s -> %s\n", server->glove_path().c_str(), server->glove_pty().c_str());
  std::printf("camera:     lintel --no-gui --source sim:%s --sim-link %s\n",
              load.scene->name.c_str(), dir.c_str());
  std::fflush(stdout);
  int sig = 0;
  sigwait(&stop, &sig);
  std::fprintf(stderr, "lintel-sim-devices: %s, stopping\n", strsignal(sig));
  return 0;
}
