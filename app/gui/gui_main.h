// The GUI entry point of `lintel` (without --no-gui).
#pragma once

#include "app/cli/cli_args.h"
#include "core/config/config.h"

namespace lintel {

// Runs the tuning bench; returns the process exit code. --screenshot FILE grabs the window
// once the first frame is painted and exits (for documentation and smoke tests).
int RunGui(int argc, char** argv, const GuiArgs& options, const Config* config);

}  // namespace lintel
