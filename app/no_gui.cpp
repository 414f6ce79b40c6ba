// The bench's entry point in a build without Qt (-DLINTEL_BUILD_GUI=OFF, as on the chair):
// every --no-gui command works; asking for the bench says how to get it.
#include <iostream>

#include "app/cli/commands.h"
#include "app/gui/gui_main.h"

namespace lintel {

int RunGui(int, char**, const GuiArgs&, const Config*) {
  std::cerr << "lintel: this build has no GUI (configured with -DLINTEL_BUILD_GUI=OFF); run a "
               "headless command with --no-gui, or rebuild with -DLINTEL_BUILD_GUI=ON for the "
               "bench\n";
  return kExitUsage;
}

}  // namespace lintel
