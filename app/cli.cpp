// argv parsing for the runner and its sub-commands.
#include <cmath>
#include "app/cli.h"

#include <charconv>
#include <sstream>

#include "core/param_table.h"

namespace lintel {
namespace {

bool ParseInt(const std::string& text, int* out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// Whole string, finite: "nan" and "inf" are not numbers a flag can mean.
bool ParseDouble(const std::string& text, double* out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(*out);
}

}  // namespace

std::string UsageText() {
  return R"(usage: lintel [--no-gui] [COMMAND] [OPTIONS]

Without --no-gui, lintel opens the tuning bench (GUI). With --no-gui it runs headless.

GUI options: --source SPEC or just SPEC (`lintel walk.mp4`; else the last session's), --config FILE, --preset NAME,
  --set KEY=VALUE, --frame N, --theme system|light|dark, --fresh (do not restore the
  last session), --layout tune|metrics|devices|run (View > Layout), --geometry WxH (the
  window's size, e.g. 1024x700),
  --screenshot FILE (grab the window once the first frame is painted, then exit),
  --label-mode (start in the labelling mode: the labels file beside a video, or YOLO files
  beside an image folder; Edit > Labels lists the keys),
  --calibration-demo (capture samples of the synthetic target at 0.8-4.2 m and fit them),
  --devices controller|glove|camera|packets (open the device panels on that tab; with
  --screenshot, grab them instead), --sim-devices (start the simulated controller and
  glove on pseudo-terminals and connect to them), --run SCENE (run mode: the closed loop on
  sim:SCENE, followed live; with --screenshot, 12 s of it, then the last verified doorway),
  --metrics DIR|sim:SCENE|VIDEO (attach a labelled set to the metrics panel; --labels DIR,
  or --labels FILE.jsonl for a video, with --frames A-B;
  --max-frames N; with --screenshot, grab the window and FILE-panel.png once computed),
  --tune-demo N (then tune on it, 3 folds of N evaluations; with --screenshot, also
  FILE-tune.png)

Commands (headless):
  loop                the closed loop as on the chair, in real time: Search, Verify with
                      the laser, Notify on the glove; on a sim: source (the default) with
                      the simulated controller and glove on ptys, else with the config's
                      devices. --log FILE (JSON lines), --summary FILE, --record FILE,
                      --replay FILE, --duration S, --sim-repeat, --sim-fault
                      KIND@START[+DURATION] (unplug, stall, noise, laser-dead,
                      laser-forge: a "laser on" the host never sent, at the controller)
  run                 detect doorways in a source (the default command); on a sim:
                      source each frame is also scored against the ground truth
  eval                score detections against YOLO labels (--images, --labels), against a
                      video's per-frame labels (--source VIDEO --labels FILE.jsonl, with
                      --frames A-B for part of it), or against a sim: source's ground
                      truth (--source sim:SCENE)
  tune                search the parameters (CMA-ES over the table's ranges) for the best
                      F1 at the best score threshold, with k-fold cross-validation, on
                      --images/--labels or --source sim:SCENE; writes tuned.json,
                      report.md, search.png and search.jsonl into --report-dir
  check               re-run the frames of a bookmarks file (File > Export bookmarks in
                      the GUI) and say per bookmark whether its note still holds
                      (--bookmarks FILE); exit 4 when a frame marked correct changed
  calibrate           fit the laser range finder (--samples FILE, or --sim-distances
                      0.8,1.2,... to capture them from the synthetic world); prints
                      the fit, residuals, leave-one-out error and gates;
                      --save-calibration CONFIG writes it only if accepted (exit 4 if not);
                      --capture --distance M --append FILE measures a sample from the rig:
                      laser pairs of a flat target M metres away (tape-measured) from
                      the config's camera and controller, or --source (sim:calibration
                      places the synthetic target at M, with simulated devices, or
                      --sim-link DIR); --pairs N (default 5), --columns A-B (the
                      target's image columns; default the widest flat stripe); a
                      recording (--source FILE.rec) gives its laser pairs instead
  verify              laser verification over a sim: scene against its ground truth
                      (--source sim:SCENE); exit 4 if anything false was verified
  sheet               contact sheet of every built-in scene: laser off, laser on, and
                      detections with ground truth (--out FILE.png, --sheet-time S)

Configuration (all commands):
  --config FILE       JSON config (as the GUI exports it)
  --preset NAME       default | thesis (the base the config file and --set apply to)
  --set KEY=VALUE     override one parameter; repeatable (see docs/parameters.md)
  --dump-config       print the effective configuration as JSON and exit
  --param-docs        print the parameter reference (docs/parameters.md) and exit
  --save-config FILE  write the effective configuration (atomically) and exit
  --frame-fit MODE    fit | stretch | native: how inputs reach camera size 640x480
                      (default fit: scaled to fit 640x480 with the aspect ratio kept,
                      as an undistorting camera delivers; stretch: exactly 640x480)

Synthetic world (sources named sim:SCENE; see docs/sim-scenes.md):
  --scenes            list the built-in scenes and exit
  --dump-scene NAME   print a scene's JSON (a starting point for your own) and exit
  --scene-docs        print the scene file reference (docs/sim-scenes.md) and exit
  --sim-seed N        texture and noise seed (default: the scene's)
  --sim-speed X       chair speed in m/s (default: the scene's, 0.8)
  --sim-laser MODE    off | on | alternate (on for odd frames); default off
  --sim-link DIR      take pan/tilt/laser from a running lintel-sim-devices
  --truth FILE        write the ground truth of every frame as JSON lines

run:
  --source PATH       video file, image file, folder of images, or sim:SCENE
                      (default: sim:corridor, the built-in synthetic corridor)
  --out FILE          JSON lines, one per frame (default: standard output)
  --save-every N      save a composite image every N frames into --save-dir
  --save-dir DIR
  --max-frames N      stop after N frames
  --quiet             no progress on standard error

eval:
  --images DIR        images
  --labels DIR        YOLO label files, <image stem>.txt
  --iou X             minimum IoU for a match (default 0.3)
  --hn-iou X          minimum IoU with a cabinet or fridge box for a hard-negative hit
                      (default 0.1)
  --out FILE          per-image JSON lines
  --save-dir DIR      one picture per image: labelled doors green, matched detections
                      yellow, false positives red, cabinet and fridge boxes grey

  --summary FILE      the totals and the precision-recall curve as JSON

tune:
  --images DIR --labels DIR, or --source sim:SCENE (--stride N: every N-th frame,
                      --max-frames N); --iou and --hn-iou as for eval
  --folds K           cross-validation folds (default 5; 1: no cross-validation)
  --budget N          evaluations per search (default 200; K + 1 searches)
  --time-budget S     stop searching after S seconds in all
  --seed N            random seed of the folds and the search (default 1)
  --tune-threshold    also choose score.min (objective: F1 at the best threshold)
  --tune-keys A,B     parameters to search (default: every numeric detector and score
                      parameter the configured methods use)
  --report-dir DIR    where the results go (default ./tune)

Exit codes: 0 ok, 1 bad usage or config, 2 cannot open input or output,
3 some frames or images unreadable (results so far kept), 4 check found a regression,
130 interrupted.
)";
}

std::optional<CliOptions> ParseCli(int argc, char** argv, std::string* error) {
  CliOptions o;
  auto need = [&](int& i, const std::string& flag) -> std::optional<std::string> {
    if (i + 1 >= argc) {
      *error = flag + " needs a value";
      return std::nullopt;
    }
    return std::string(argv[++i]);
  };
  bool command_seen = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::optional<std::string> v;
    if (a == "--no-gui") {
      o.no_gui = true;
    } else if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--dump-config") {
      o.dump_config = true;
    } else if (a == "--param-docs") {
      o.param_docs = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--verbose") {
      o.verbose = true;
    } else if (a == "--scenes") {
      o.list_scenes = true;
    } else if (a == "--scene-docs") {
      o.scene_docs = true;
    } else if (a == "--calibration-demo") {
      o.calibration_demo = true;
    } else if (a == "--label-mode") {
      o.label_mode = true;
    } else if (a == "--devices") {
      if (!(v = need(i, a))) return std::nullopt;
      if (*v != "controller" && *v != "glove" && *v != "camera" && *v != "packets") {
        *error = "--devices: expected controller, glove, camera or packets, got '" + *v + "'";
        return std::nullopt;
      }
      o.devices_tab = *v;
    } else if (a == "--run") {
      if (!(v = need(i, a))) return std::nullopt;
      o.run_scene = *v;
    } else if (a == "--sim-devices") {
      o.sim_devices = true;
    } else if (a == "--fresh") {
      o.gui_fresh = true;
    } else if (a == "--theme") {
      if (!(v = need(i, a))) return std::nullopt;
      if (*v != "system" && *v != "light" && *v != "dark") {
        *error = "--theme: expected system, light or dark, got '" + *v + "'";
        return std::nullopt;
      }
      o.theme = *v;
    } else if (a == "--layout") {
      if (!(v = need(i, a))) return std::nullopt;
      if (*v != "tune" && *v != "metrics" && *v != "devices" && *v != "run") {
        *error = "--layout: expected tune, metrics, devices or run, got '" + *v + "'";
        return std::nullopt;
      }
      o.layout = *v;
    } else if (a == "--geometry") {
      if (!(v = need(i, a))) return std::nullopt;
      const auto x = v->find('x');
      if (x == std::string::npos || !ParseInt(v->substr(0, x), &o.window_width) ||
          !ParseInt(v->substr(x + 1), &o.window_height) || o.window_width < 640 || o.window_height < 480) {
        *error = "--geometry: expected WxH in pixels, at least 640x480, got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--screenshot") {
      if (!(v = need(i, a))) return std::nullopt;
      o.screenshot = *v;
    } else if (a == "--frame") {
      if (!(v = need(i, a))) return std::nullopt;
      if (!ParseInt(*v, &o.start_frame) || o.start_frame < 0) {
        *error = "--frame: expected a non-negative integer, got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--sim-seed") {
      if (!(v = need(i, a))) return std::nullopt;
      int n = 0;
      if (!ParseInt(*v, &n) || n <= 0) {
        *error = "--sim-seed: expected a positive integer, got '" + *v + "'";
        return std::nullopt;
      }
      o.sim.sim_seed = static_cast<unsigned>(n);
    } else if (a == "--sim-speed" || a == "--sheet-time") {
      if (!(v = need(i, a))) return std::nullopt;
      double x = 0;
      const double hi = a == "--sim-speed" ? 3.0 : 600.0;
      if (!ParseDouble(*v, &x) || !(x > 0) || x > hi) {
        *error =
            a + ": expected a number in (0, " + std::to_string(int(hi)) + "], got '" + *v + "'";
        return std::nullopt;
      }
      (a == "--sim-speed" ? o.sim.sim_speed : o.sheet_time_s) = x;
    } else if (a == "--sim-laser") {
      if (!(v = need(i, a))) return std::nullopt;
      if (*v == "off")
        o.sim.sim_laser = SimLaser::kOff;
      else if (*v == "on")
        o.sim.sim_laser = SimLaser::kOn;
      else if (*v == "alternate")
        o.sim.sim_laser = SimLaser::kAlternate;
      else {
        *error = "--sim-laser: expected off, on or alternate, got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--samples" || a == "--save-calibration") {
      if (!(v = need(i, a))) return std::nullopt;
      (a == "--samples" ? o.samples_file : o.save_calibration) = *v;
    } else if (a == "--sim-distances") {
      if (!(v = need(i, a))) return std::nullopt;
      std::string item;
      std::stringstream list(*v);
      while (std::getline(list, item, ',')) {
        double d = 0;
        if (!ParseDouble(item, &d)) {
          *error = "--sim-distances: '" + item + "' is not a number (metres, comma separated)";
          return std::nullopt;
        }
        o.sim_distances.push_back(d);
      }
    } else if (a == "--sim-link" || a == "--truth" || a == "--dump-scene" || a == "--bookmarks") {
      if (!(v = need(i, a))) return std::nullopt;
      if (a == "--bookmarks") o.bookmarks_file = *v;
      if (a == "--sim-link") o.sim.sim_link = *v;
      if (a == "--truth") o.truth_out = *v;
      if (a == "--dump-scene") o.dump_scene = *v;
    } else if (a == "--config" || a == "--preset" || a == "--set" || a == "--source" ||
               a == "--out" || a == "--save-dir" || a == "--save-config" || a == "--images" ||
               a == "--labels" || a == "--frame-fit") {
      if (!(v = need(i, a))) return std::nullopt;
      if (a == "--config") o.config_file = *v;
      if (a == "--preset") o.preset = *v;
      if (a == "--set") o.overrides.push_back(*v);
      if (a == "--source") o.source = *v, o.source_given = true;
      if (a == "--out") o.out = *v;
      if (a == "--save-dir") o.save_dir = *v;
      if (a == "--save-config") o.save_config = *v;
      if (a == "--images") o.images_dir = *v;
      if (a == "--labels") o.labels_dir = *v;
      if (a == "--frame-fit") {
        const auto fit = FrameFitFromString(*v);
        if (!fit) {
          *error = "--frame-fit: expected stretch, fit or native, got '" + *v + "'";
          return std::nullopt;
        }
        o.frame_fit = *fit;
      }
    } else if (a == "--save-every" || a == "--max-frames") {
      if (!(v = need(i, a))) return std::nullopt;
      int n = 0;
      if (!ParseInt(*v, &n) || n < 0) {
        *error = a + ": expected a non-negative integer, got '" + *v + "'";
        return std::nullopt;
      }
      (a == "--save-every" ? o.save_every : o.max_frames) = n;
    } else if (a == "--iou" || a == "--hn-iou") {
      if (!(v = need(i, a))) return std::nullopt;
      double& target = a == "--iou" ? o.min_iou : o.hard_negative_iou;
      if (!ParseDouble(*v, &target) || target <= 0 || target > 1) {
        *error = a + ": expected a number in (0, 1], got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--folds" || a == "--budget" || a == "--seed" || a == "--stride") {
      if (!(v = need(i, a))) return std::nullopt;
      int n = 0;
      if (!ParseInt(*v, &n) || n < 1) {
        *error = a + ": expected a positive integer, got '" + *v + "'";
        return std::nullopt;
      }
      if (a == "--folds") o.tune_folds = n;
      if (a == "--budget") o.tune_budget = n;
      if (a == "--seed") o.tune_seed = static_cast<unsigned>(n);
      if (a == "--stride") o.tune_stride = n;
    } else if (a == "--time-budget") {
      if (!(v = need(i, a))) return std::nullopt;
      if (!ParseDouble(*v, &o.tune_seconds) || o.tune_seconds <= 0) {
        *error = "--time-budget: expected seconds, got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--tune-keys") {
      if (!(v = need(i, a))) return std::nullopt;
      std::string item;
      std::stringstream list(*v);
      while (std::getline(list, item, ',')) {
        if (!item.empty()) o.tune_keys.push_back(item);
      }
    } else if (a == "--report-dir") {
      if (!(v = need(i, a))) return std::nullopt;
      o.report_dir = *v;
    } else if (a == "--log") {
      if (!(v = need(i, a))) return std::nullopt;
      o.log_file = *v;
    } else if (a == "--summary") {
      if (!(v = need(i, a))) return std::nullopt;
      o.summary_file = *v;
    } else if (a == "--record") {
      if (!(v = need(i, a))) return std::nullopt;
      o.record_file = *v;
    } else if (a == "--replay") {
      if (!(v = need(i, a))) return std::nullopt;
      o.replay_file = *v;
    } else if (a == "--sim-fault") {
      if (!(v = need(i, a))) return std::nullopt;
      o.sim_faults.push_back(*v);
    } else if (a == "--metrics") {
      if (!(v = need(i, a))) return std::nullopt;
      o.metrics_spec = *v;
    } else if (a == "--tune-demo") {
      if (!(v = need(i, a))) return std::nullopt;
      if (!ParseInt(*v, &o.tune_demo) || o.tune_demo < 1) {
        *error = "--tune-demo: expected evaluations per search, got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--tune-threshold") {
      o.tune_threshold = true;
    } else if (a == "--capture") {
      o.capture = true;
    } else if (a == "--distance") {
      if (!(v = need(i, a))) return std::nullopt;
      if (!ParseDouble(*v, &o.distance_m) || !(o.distance_m >= 0.3 && o.distance_m <= 10)) {
        *error = "--distance: expected metres from 0.3 to 10 (tape-measured, laser to target), got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--append") {
      if (!(v = need(i, a))) return std::nullopt;
      o.append_file = *v;
    } else if (a == "--pairs") {
      if (!(v = need(i, a))) return std::nullopt;
      o.capture_pairs_given = true;
      if (!ParseInt(*v, &o.capture_pairs) || o.capture_pairs < 1 || o.capture_pairs > 50) {
        *error = "--pairs: expected 1 to 50 laser pairs, got '" + *v + "'";
        return std::nullopt;
      }
    } else if (a == "--columns") {
      if (!(v = need(i, a))) return std::nullopt;
      const auto dash = v->find('-');
      int first = 0, last = 0;
      if (dash == std::string::npos || !ParseInt(v->substr(0, dash), &first) || !ParseInt(v->substr(dash + 1), &last) ||
          first < 0 || last < first + 19 || last > 639) {
        *error = "--columns: expected A-B, image columns 0-639 at least 20 wide, got '" + *v + "'";
        return std::nullopt;
      }
      o.columns_first = first;
      o.columns_last = last;
    } else if (a == "--sim-repeat") {
      o.sim_repeat = true;
    } else if (a == "--frames") {
      if (!(v = need(i, a))) return std::nullopt;
      const auto dash = v->find('-');
      int first = 0, last = 0;
      if (dash == std::string::npos || !ParseInt(v->substr(0, dash), &first) || !ParseInt(v->substr(dash + 1), &last) ||
          first < 0 || last < first) {
        *error = "--frames: expected A-B, frame numbers from 0 with A <= B, got '" + *v + "'";
        return std::nullopt;
      }
      o.frames_first = first;
      o.frames_last = last;
    } else if (a == "--duration") {
      if (!(v = need(i, a))) return std::nullopt;
      char* end = nullptr;
      o.duration_s = std::strtod(v->c_str(), &end);
      if (end == v->c_str() || *end || !std::isfinite(o.duration_s) || o.duration_s < 0) {
        *error = "--duration: expected seconds (finite, not negative), got '" + *v + "'";
        return std::nullopt;
      }
    } else if (!command_seen && (a == "run" || a == "eval" || a == "tune" || a == "sheet" || a == "check" ||
                                 a == "calibrate" || a == "verify" || a == "loop")) {
      o.command = a;
      command_seen = true;
    } else if (!o.no_gui && !o.source_given && !a.empty() && a[0] != '-') {
      // `lintel walk.mp4`: a viewer takes a plain file (or sim:SCENE) argument as its source.
      o.source = a;
      o.source_given = true;
    } else {
      *error = "unknown argument '" + a + "' (see lintel --help)";
      return std::nullopt;
    }
  }
  if (!PresetFromString(o.preset)) {
    *error = "--preset: unknown preset '" + o.preset + "' (expected default or thesis)";
    return std::nullopt;
  }
  if (o.command == "run" && o.save_every > 0 && o.save_dir.empty()) {
    *error = "--save-every needs --save-dir";
    return std::nullopt;
  }
  const bool sim_eval = o.source.rfind("sim:", 0) == 0 && o.images_dir.empty();
  // A video (or recording) scored against a video labels file: --source with --labels FILE.
  const bool video_eval = o.images_dir.empty() && !o.labels_dir.empty() && o.source_given && !sim_eval;
  if (o.command == "eval" && !o.help && !o.dump_config && o.save_config.empty() && !sim_eval && !video_eval &&
      (o.images_dir.empty() || o.labels_dir.empty())) {
    *error = "eval needs --images DIR and --labels DIR, --source VIDEO and --labels FILE.jsonl, or --source sim:SCENE";
    return std::nullopt;
  }
  if (o.command == "tune" && !o.help && !sim_eval &&
      (o.images_dir.empty() || o.labels_dir.empty())) {
    *error = "tune needs --images DIR and --labels DIR, or --source sim:SCENE";
    return std::nullopt;
  }
  if (o.command == "check" && o.bookmarks_file.empty() && !o.help) {
    *error = "check needs --bookmarks FILE";
    return std::nullopt;
  }
  if (o.command == "calibrate" && o.capture && !o.help) {
    if (o.distance_m <= 0 || o.append_file.empty()) {
      *error = "calibrate --capture needs --distance M (the tape-measured distance) and --append FILE";
      return std::nullopt;
    }
  } else if (o.command == "calibrate" && o.samples_file.empty() && o.sim_distances.empty() && !o.help) {
    *error = "calibrate needs --samples FILE, --sim-distances LIST or --capture --distance M --append FILE";
    return std::nullopt;
  }
  if (o.command == "sheet" && o.out.empty()) {
    *error = "sheet needs --out FILE.png";
    return std::nullopt;
  }
  return o;
}

std::optional<Config> ResolveConfig(const CliOptions& o, std::vector<std::string>* errors) {
  Config config;
  config.detector = MakePreset(*PresetFromString(o.preset));
  if (!o.config_file.empty()) {
    ConfigLoad load = LoadConfigFile(o.config_file, config);
    if (!load.config) {
      *errors = std::move(load.errors);
      return std::nullopt;
    }
    config = *load.config;
  }
  for (const std::string& assignment : o.overrides) {
    std::string error;
    if (!ApplyOverride(assignment, &config.detector, &error)) errors->push_back(error);
  }
  if (!errors->empty()) return std::nullopt;
  return config;
}

}  // namespace lintel
