// A signal only sets a flag; the frame loop checks it between frames. SIGHUP (an ssh session
// to the chair dropped) and SIGPIPE (`lintel ... | head`) stop a run the way SIGTERM does:
// the laser off, the summary written, the exit code said; never a silent death.
#include "app/cli/interrupt.h"

#include <atomic>
#include <csignal>

namespace lintel {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnSignal(int) { g_interrupted.store(true); }

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action = {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaction(s, &action, nullptr);
}

bool InterruptRequested() { return g_interrupted.load(); }

}  // namespace lintel
