// SIGINT / SIGTERM handling: the runner finishes the frame in hand, flushes and exits.
#pragma once

namespace lintel {

void InstallInterruptHandlers();
bool InterruptRequested();

}  // namespace lintel
