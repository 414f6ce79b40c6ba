// What each command reads from the command line: one struct per command, each with its own
// Declare (its options, with their value names, ranges and units: cli_args.cpp) and Check (what
// the options say together, "" when they are fine). Every command's struct holds the global
// options (GlobalArgs) and the groups it shares with others, and nothing that it does not read.
#pragma once

#include <string>
#include <vector>

#include "core/sources/camera_frame.h"
#include "core/sources/frame_source.h"

namespace CLI {
class App;
}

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

// The options of every command (`lintel --help`), before or after the command word.
struct GlobalArgs {
  bool no_gui = false;
  bool help = false;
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
  std::string source = "sim:corridor";
  bool source_given = false;  // --source on the command line (the bench else restores the last)
  bool quiet = false;
  bool verbose = false;
  SourceOptions sim;  // the synthetic world's seed, speed, laser and device link

  // --dump-config or --save-config: the command's own checks do not apply.
  bool ExitsEarly() const { return dump_config || !save_config.empty(); }
  // Declared on the program itself.
  void Declare(CLI::App* app);
};

struct IouArgs {
  double min_iou = 0.3;
  double hard_negative_iou = 0.1;
  void Declare(CLI::App* app);
};

// A labelled set: YOLO images, a video's labels, a stills file, a suite of buildings (or, with
// none of them, the --source sim: scene's truth).
struct LabelledArgs : IouArgs {
  std::string images_dir;
  std::string labels_dir;  // YOLO folder, or a video labels file (JSON lines)
  std::string stills_file;
  std::string suite_file;
  std::string leave_out;                   // --suite: the building left out
  int frames_first = 0, frames_last = -1;  // --frames A-B: the labelled frames scored
  int max_frames = -1;
  void Declare(CLI::App* app);
  // What kind of set the options name, given the global --source.
  bool SimSet(const GlobalArgs& g) const;
  bool VideoSet(const GlobalArgs& g) const;
  bool SuiteOrStills() const;
  // "" or what is missing for `command` (eval, tune, train) to have a set.
  std::string Check(const GlobalArgs& g, const std::string& command) const;
};

// Composites and per-item lines.
struct OutputArgs {
  std::string out;  // "" = stdout (run)
  int save_every = 0;
  std::string save_dir;
};

// Judging on items the search or the training never saw, and the sim: frames used.
struct SplitArgs {
  double split = 0;          // --split F: the first F of each building's items train
  std::string own_building;  // --building B: (--suite, --split) only B is split, the rest train
  int stride = 1;            // --stride N: every N-th frame of a sim: scene
  void Declare(CLI::App* app);
  std::string Check(const LabelledArgs& l) const;
};

struct RunArgs : GlobalArgs, OutputArgs, IouArgs {
  int max_frames = -1;
  std::string truth_out;  // ground-truth JSON lines of a sim: source
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct EvalArgs : GlobalArgs, LabelledArgs, OutputArgs {
  std::string summary_file;
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct TuneArgs : GlobalArgs, LabelledArgs, SplitArgs {
  int folds = 5;                  // --folds K
  int budget = 200;               // --budget N: evaluations per search
  double seconds = 0;             // --time-budget S for the whole run (0: none)
  unsigned seed = 1;              // --seed N
  bool tune_threshold = false;    // --tune-threshold
  std::vector<std::string> keys;  // --tune-keys a,b,c (default: what the methods use)
  std::string report_dir = "tune";
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct TrainArgs : GlobalArgs, LabelledArgs, SplitArgs {
  int trees = 100;                   // --trees N: boosting rounds
  std::vector<std::string> ignored;  // --ignore-features NAME,...: measurements not used
  int depth = 3;                     // --depth D: of each tree
  unsigned seed = 1;                 // --seed N
  std::string report_dir = "train";
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct SheetArgs : GlobalArgs, IouArgs {
  std::string out;
  double sheet_time_s = 4.0;
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct CheckArgs : GlobalArgs {
  std::string bookmarks_file;
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct CalibrateArgs : GlobalArgs {
  std::string samples_file;
  std::vector<double> sim_distances;
  std::string save_calibration;  // --save-calibration CONFIG
  std::string out;               // the samples as captured (with --sim-distances)
  bool capture = false;          // --capture: measure a sample from the rig (laser pairs)
  double distance_m = 0;         // --distance M: the tape-measured distance to the target
  std::string append_file;       // --append FILE: the samples file the capture adds to
  int capture_pairs = 5;         // --pairs N
  bool capture_pairs_given = false;
  bool centre = false;                        // --centre: the pan/tilt unit ahead and level first
  int columns_first = -1, columns_last = -1;  // --columns A-B: the target's columns (px)
  void Declare(CLI::App* app);
  std::string Check() const;
};

struct VerifyArgs : GlobalArgs {
  int max_frames = -1;
  void Declare(CLI::App* app);
  std::string Check() const { return {}; }
};

struct LoopArgs : GlobalArgs {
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
  void Declare(CLI::App* app);
  std::string Check() const { return {}; }
};

// The bench (`lintel gui`, implied without --no-gui).
struct GuiArgs : GlobalArgs, LabelledArgs {
  bool gui_fresh = false;         // --fresh: do not restore the last session
  std::string screenshot;         // --screenshot FILE: grab the window once painted, then exit
  bool label_mode = false;        // --label-mode: open the bench in the labelling mode
  bool calibration_demo = false;  // --calibration-demo: capture synthetic samples and fit
  std::string devices_tab;        // --devices TAB: open the device panels on TAB
  bool sim_devices = false;       // --sim-devices: start the simulated controller and glove
  std::string metrics_spec;       // --metrics DIR|sim:SCENE: attach a labelled set
  int tune_demo = 0;              // --tune-demo N: then tune with N evaluations per search
  std::string run_scene;          // --run SCENE: open run mode and run the loop on sim:SCENE
  int start_frame = 0;            // --frame N
  std::string theme;              // --theme system|light|dark (else the saved choice)
  std::string layout;             // --layout tune|metrics|devices|run
  int window_width = 0, window_height = 0;  // --geometry WxH
  // The positional source (`lintel walk.mp4`) is a global option's value: it goes to `global`.
  void Declare(CLI::App* app, GlobalArgs* global);
  std::string Check() const {
    return !leave_out.empty() && suite_file.empty() ? "--leave-out names a building of a --suite"
                                                    : "";
  }
};

// Every option of `app` and its sub-commands whose value names a file or folder is checked as
// one (not empty, not an option).
void CheckPathNames(CLI::App* app);

}  // namespace lintel
