// Command-line options of the headless runner, parsed from argv without any Qt.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/sources/camera_frame.h"
#include "core/sources/frame_source.h"

namespace lintel {

// Exit codes of `lintel --no-gui` (documented in the README).
enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,         // bad flag, bad config file or bad --set
  kExitCannotOpen = 2,    // source, labels or output cannot be opened
  kExitPartial = 3,       // some frames or images could not be read; results so far kept
  kExitCheckFailed = 4,   // check: a bookmark marked correct no longer gives its detections
  kExitInterrupted = 130  // SIGINT or SIGTERM; the frame in hand was finished and flushed
};

struct CliOptions {
  std::string command = "run";  // run | eval | tune | sheet | check | calibrate | verify | loop
  bool no_gui = false;
  bool help = false;
  std::string help_text;  // with --help: the help of the command it followed
  bool version = false;
  bool dump_config = false;
  bool param_docs = false;
  bool list_scenes = false;
  bool scene_docs = false;
  std::string dump_scene;  // print this scene's JSON and exit
  std::string save_config;
  std::string config_file;
  std::string preset = "default";
  std::vector<std::string> overrides;
  FrameFit frame_fit = FrameFit::kFit;
  // run
  std::string source = "sim:corridor";
  std::string out;  // "" = stdout
  int save_every = 0;
  std::string save_dir;
  int max_frames = -1;
  bool quiet = false;
  bool verbose = false;
  // synthetic world (sim: sources)
  SourceOptions sim;
  std::string truth_out;  // ground-truth JSON lines of a sim: source
  double sheet_time_s = 4.0;
  // check
  std::string bookmarks_file;
  // calibrate
  std::string samples_file;
  std::vector<double> sim_distances;
  std::string save_calibration;  // --save-calibration CONFIG
  bool capture = false;          // --capture: measure a sample from the rig (laser pairs)
  double distance_m = 0;         // --distance M: the tape-measured distance to the target
  std::string append_file;       // --append FILE: the samples file the capture adds to
  int capture_pairs = 5;         // --pairs N
  bool centre = false;           // --centre: drive the pan/tilt unit ahead and level first
  bool capture_pairs_given = false;
  int columns_first = -1, columns_last = -1;  // --columns A-B: the target's columns (px)
  // loop
  std::string log_file;                 // --log FILE: JSON lines of everything the loop did
  std::string summary_file;             // --summary FILE
  std::string record_file;              // --record FILE
  std::string replay_file;              // --replay FILE
  std::vector<std::string> sim_faults;  // --sim-fault KIND@START[+DURATION]
  bool sim_repeat = false;              // --sim-repeat: the sim path starts again at its end
  double duration_s = 0;   // --duration S: stop after S seconds (0 = at the source's end)
  bool speech = false;     // --speech: notify.speech on (phrases spoken beside the glove)
  std::string speech_wav;  // --speech-wav DIR: each phrase as a WAV file
  std::string speech_device = "default";  // --speech-device PCM: ALSA output ("none": no sound)
  std::string speech_phrases;             // --speech-phrases FILE: a translated phrase table
  // GUI
  bool source_given = false;      // --source on the command line (else the last one is restored)
  bool gui_fresh = false;         // --fresh: do not restore the last session
  std::string screenshot;         // --screenshot FILE: grab the window once painted, then exit
  bool label_mode = false;        // --label-mode: open the bench in the labelling mode
  bool calibration_demo = false;  // --calibration-demo: capture synthetic samples and fit
  std::string devices_tab;        // --devices TAB: open the device panels on TAB
  bool sim_devices = false;       // --sim-devices: start the simulated controller and glove
  std::string metrics_spec;       // --metrics DIR|sim:SCENE: attach a labelled set (GUI)
  int tune_demo = 0;              // --tune-demo N: then tune with N evaluations per search
  std::string run_scene;          // --run SCENE: open run mode and run the loop on sim:SCENE
  int start_frame = 0;            // --frame N
  std::string theme;              // --theme system|light|dark (else the saved choice)
  std::string layout;             // --layout tune|metrics|devices|run
  int window_width = 0, window_height = 0;  // --geometry WxH
  // eval
  std::string images_dir;
  std::string labels_dir;                  // YOLO folder, or a video labels file (JSON lines)
  std::string stills_file;                 // a stills labels file (its images in images_dir)
  std::string suite_file;                  // several buildings' sets
  std::string leave_out;                   // --suite: the building left out
  int frames_first = 0, frames_last = -1;  // --frames A-B: the labelled frames scored
  double min_iou = 0.3;
  double hard_negative_iou = 0.1;
  // tune
  int tune_folds = 5;                  // --folds K
  int tune_budget = 200;               // --budget N: evaluations per search
  double tune_seconds = 0;             // --time-budget S for the whole run (0: none)
  unsigned tune_seed = 1;              // --seed N
  bool tune_threshold = false;         // --tune-threshold
  int tune_stride = 1;                 // --stride N: every N-th frame of a sim: scene
  std::vector<std::string> tune_keys;  // --tune-keys a,b,c (default: what the methods use)
  std::string report_dir = "tune";     // --report-dir DIR ("train" for train)
  // tune and train: judge on items never searched or trained on
  double split = 0;          // --split F: the first F of each building's items train
  std::string own_building;  // --building B: (--suite, --split) only B is split, the rest train
  // train
  int train_trees = 100;                   // --trees N: boosting rounds
  std::vector<std::string> train_ignored;  // --ignore-features NAME,...: measurements not used
  int train_depth = 3;                     // --depth D: of each tree
};

// Parses argv; nullopt with *error set on a bad command line.
std::optional<CliOptions> ParseCli(int argc, char** argv, std::string* error);

// Preset, then the config file (which may name its own preset), then each --set.
std::optional<Config> ResolveConfig(const CliOptions& options, std::vector<std::string>* errors);

// The generated help: the whole program's, or one command's ("gui" for the bench).
std::string UsageText(const std::string& command = "");

}  // namespace lintel
