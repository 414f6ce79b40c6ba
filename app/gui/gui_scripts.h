// The bench's scripted starts, one per command-line option (gui_scripts.cpp).
#pragma once

#include "app/cli/cli_args.h"
#include "core/config/config.h"

namespace lintel {

class MainWindow;

// --run SCENE: run mode on the loop, live; false when it cannot start (said on stderr).
bool StartRunMode(MainWindow& window, const GuiArgs& o);
// --devices TAB: the device panels on that tab.
void ShowDevicesTab(MainWindow& window, const GuiArgs& o);
// --metrics SET (and --tune-demo N): the metrics panel attached, the tune dialog run.
void AttachMetricsScript(MainWindow& window, const GuiArgs& o);
// --calibration-demo: samples of the synthetic target captured at 0.8-4.2 m and fitted.
void RunCalibrationDemo(MainWindow& window, const GuiArgs& o);
// --screenshot FILE alone: the window grabbed once the first frame is painted.
void ScreenshotWhenPainted(MainWindow& window, const GuiArgs& o);

}  // namespace lintel
