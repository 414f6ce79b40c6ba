// The headless sub-commands of `lintel --no-gui`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/cli/cli_args.h"
#include "core/config/config.h"
#include "core/sources/frame_source.h"

namespace lintel {

// Detects doorways frame by frame; JSON lines out, optional composites. Returns an ExitCode.
int RunDetect(const RunArgs& options, const Config& config);

// Scores the detector against YOLO labels and prints recall, precision and hard negatives.
int RunEval(const EvalArgs& options, const Config& config);

// `eval --summary FILE`: the set's metrics as JSON, written atomically; false (said) on failure.
bool WriteSummary(const std::string& path, const nlohmann::json& summary);

// `tune`: parameter search with k-fold cross-validation on labelled images or a sim: scene;
// writes the tuned config, a report and a plot of the search into --report-dir.
int RunTune(const TuneArgs& options, const Config& config);
// `train`: the candidate scorer on a labelled set (train_command.cpp).
int RunTrain(const TrainArgs& options, const Config& config);

// Scores the detector on a sim: source against its ground truth, per trap type.
int RunSimEval(const EvalArgs& options, const Config& config);

// Re-checks the bookmarks of a regression file under the current configuration.
int RunCheck(const CheckArgs& options, const Config& config);

// Fits the laser model (samples file or captured from the synthetic world); saves it into a
// config only when it passes its gates.
int RunCalibrate(const CalibrateArgs& options, const Config& config);
// `calibrate --capture`: one sample measured from laser pairs on the rig, appended to a file.
int RunCalibrateCapture(const CalibrateArgs& options, const Config& config);
// The calibration the synthetic camera gets when the config has none (nullopt if it fails).
std::optional<LaserCalibration> SimCalibration(const DetectorParams& params, std::string* report);
// Opens a source for a headless command: a camera gets the config's camera settings, and
// what it adjusted is said on stderr; on failure the error is said and nullptr returned.
std::unique_ptr<FrameSource> OpenSourceSaying(const std::string& spec, SourceOptions options,
                                              const Config& config);

// The config's calibration, else the synthetic one (its gates' report to stderr on failure).
std::optional<LaserCalibration> ConfigOrSimCalibration(const Config& config);

// Laser verification over a synthetic scene against its ground truth.
int RunVerify(const VerifyArgs& options, const Config& config);

// `loop`: the closed loop (Search, Verify, Notify) in real time; `loop --replay FILE`.
int RunLoop(const LoopArgs& options, const Config& config);
int RunReplay(const LoopArgs& options, const Config& config);

// A PNG contact sheet of every built-in scene (laser off, laser on, detections and truth).
int RunSheet(const SheetArgs& options, const Config& config);

}  // namespace lintel
