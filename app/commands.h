// The headless sub-commands of `lintel --no-gui`.
#pragma once

#include "app/cli.h"

namespace lintel {

// Detects doorways frame by frame; JSON lines out, optional composites. Returns an ExitCode.
int RunDetect(const CliOptions& options, const Config& config);

// Scores the detector against YOLO labels and prints recall, precision and hard negatives.
int RunEval(const CliOptions& options, const Config& config);

// Scores the detector on a sim: source against its ground truth, per trap type.
int RunSimEval(const CliOptions& options, const Config& config);

// Re-checks the bookmarks of a regression file under the current configuration.
int RunCheck(const CliOptions& options, const Config& config);

// A PNG contact sheet of every built-in scene (laser off, laser on, detections and truth).
int RunSheet(const CliOptions& options, const Config& config);

}  // namespace lintel
