// argv parsing for the bench and the headless runner, with CLI11: every option declared once,
// scoped to the commands that read it, the help generated from the declarations.
#include "app/cli/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/params/param_table.h"
#include "core/util/utf8.h"

namespace lintel {
namespace {

// The headless commands; `run` is the default, `gui` (the bench) is implied without --no-gui.
const char* const kCommands[] = {"run",   "eval",      "tune",   "train", "sheet",
                                 "check", "calibrate", "verify", "loop"};

template <typename T>
std::string Show(T v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Every number on the command line is read one way: the whole text (no trailing junk), finite,
// within [lo, hi]; the message names the range and the unit.
template <typename T>
CLI::Validator Within(T lo, T hi, const std::string& unit) {
  const std::string what = unit + " from " + Show(lo) + " to " + Show(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        T v{};
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        bool ok = ec == std::errc() && ptr == text.data() + text.size() && v >= lo && v <= hi;
        if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(v);
        return ok ? std::string() : "expected " + what + ", got '" + text + "'";
      },
      what);
}

// A file or folder name: not empty (`--out=` followed by another option would take that as the
// name), and not an option; a name the program writes into its own files (a samples file's
// frames) must be UTF-8, or it could not be read back. "-" is standard input or output.
bool IsPathType(const std::string& type) {
  for (const char* t : {"FILE", "DIR", "CONFIG", "DIR|FILE"})
    if (type == t) return true;
  return false;
}

CLI::Validator PathName() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty()) return "expected a file name, got nothing";
        if (text.size() > 1 && text[0] == '-')
          return "expected a file name, got '" + text + "' (an option?)";
        return {};
      },
      "");
}

// Above zero, at most `hi`: speeds, IoUs and durations that must not be zero.
CLI::Validator Positive(double hi, const std::string& unit) {
  const std::string what = unit + " in (0, " + Show(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        const bool ok = ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(v) &&
                        v > 0 && v <= hi;
        return ok ? std::string() : "expected " + what + ", got '" + text + "'";
      },
      what);
}

CLI::Validator OneOf(std::vector<std::string> names) {
  std::string list;
  for (size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        for (const std::string& n : names)
          if (text == n) return {};
        return "expected " + list + ", got '" + text + "'";
      },
      list);
}

bool ParseInt(const std::string& text, int* out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// "A-B" (--frames, --columns) and "WxH" (--geometry): two integers around a separator.
bool ParsePair(const std::string& text, char sep, int* a, int* b) {
  const auto at = text.find(sep);
  return at != std::string::npos && ParseInt(text.substr(0, at), a) &&
         ParseInt(text.substr(at + 1), b);
}

[[noreturn]] void Refuse(const std::string& flag, const std::string& message) {
  throw CLI::ValidationError(flag, message);
}

class Parser {
 public:
  explicit Parser(CliOptions* o) : o_(*o) {
    app_.set_help_flag();  // help is ours: the right command's text, then exit 0
    app_.get_formatter()->column_width(32);
    app_.require_subcommand(0, 1);
    Global();
    Gui();
    Run();
    Eval();
    Tune();
    Train();
    Sheet();
    Check();
    Calibrate();
    Verify();
    Loop();
    // Every option that names a file or folder is checked as one.
    for (CLI::App* a : app_.get_subcommands({}))
      for (CLI::Option* opt : a->get_options())
        if (IsPathType(opt->get_type_name())) opt->check(PathName());
    for (CLI::Option* opt : app_.get_options())
      if (IsPathType(opt->get_type_name())) opt->check(PathName());
    app_.footer(
        "Without --no-gui, lintel opens the tuning bench (`lintel walk.mp4`, `lintel gui "
        "--help` for its options); with --no-gui, COMMAND runs headless (default: run). "
        "`lintel --no-gui COMMAND --help` lists a command's options; the options above apply "
        "to every command.\n\nExit codes: 0 ok, 1 bad usage or config, 2 cannot open input or "
        "output, 3 some frames or images unreadable (results so far kept), 4 check found a "
        "regression, a capture or calibration was refused or something false was verified, 70 "
        "internal error, 130 interrupted.");
  }

  CLI::App& app() { return app_; }
  CLI::App* command(const std::string& name) {
    for (CLI::App* sub : app_.get_subcommands([](CLI::App*) { return true; }))
      if (sub->get_name() == name) return sub;
    return nullptr;
  }

  // The commands whose declarations have `flag` (for "--budget is an option of tune").
  std::vector<std::string> OwnersOf(const std::string& flag) {
    std::vector<std::string> owners;
    for (CLI::App* sub : app_.get_subcommands([](CLI::App*) { return true; }))
      if (sub->get_option_no_throw(flag)) owners.push_back(sub->get_name());
    return owners;
  }

  // Whether `token` is an option (of any command) that takes a value after it.
  bool TakesValue(const std::string& token) {
    if (token.rfind("--", 0) != 0 || token.find('=') != std::string::npos) return false;
    if (const CLI::Option* opt = app_.get_option_no_throw(token))
      return opt->get_expected_min() > 0;
    for (CLI::App* sub : app_.get_subcommands([](CLI::App*) { return true; }))
      if (const CLI::Option* opt = sub->get_option_no_throw(token))
        return opt->get_expected_min() > 0;
    return false;
  }

 private:
  CLI::App* Sub(const char* name, const char* help) {
    CLI::App* sub = app_.add_subcommand(name, help);
    sub->fallthrough();  // the global options may follow the command word
    sub->set_help_flag();
    sub->add_flag("-h,--help", o_.help, "this command's options");
    return sub;
  }

  void Global() {
    CLI::App* a = &app_;
    a->add_flag("-h,--help", o_.help, "print this help (or a command's, after it) and exit");
    a->add_flag("--version", o_.version, "print the version and exit");
    a->add_flag("--no-gui", o_.no_gui, "run headless: the runner instead of the bench");
    a->add_option("--config", o_.config_file, "JSON config (as the bench exports it)")
        ->type_name("FILE");
    a->add_option("--preset", o_.preset,
                  "default | thesis: the base the config file and --set apply to")
        ->type_name("NAME")
        ->check(OneOf({"default", "thesis"}));
    a->add_option("--set", o_.overrides, "override one parameter; repeatable (docs/parameters.md)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    a->add_option_function<std::string>(
         "--frame-fit",
         [this](const std::string& v) {
           const auto fit = FrameFitFromString(v);
           if (!fit) Refuse("--frame-fit", "expected stretch, fit or native, got '" + v + "'");
           o_.frame_fit = *fit;
         },
         "fit | stretch | native: how inputs reach 640x480 (default fit: aspect ratio kept)")
        ->type_name("MODE");
    a->add_flag("--dump-config", o_.dump_config, "print the effective configuration and exit");
    a->add_option("--save-config", o_.save_config,
                  "write the effective configuration (atomically) and exit")
        ->type_name("FILE");
    a->add_flag("--param-docs", o_.param_docs, "print the parameter reference and exit");
    a->add_option_function<std::string>(
         "--source",
         [this](const std::string& v) {
           o_.source = v;
           o_.source_given = true;
         },
         "video, image, folder, recording (.rec), v4l2:/dev/videoN or sim:SCENE (default "
         "sim:corridor)")
        ->type_name("SPEC")
        ->check(PathName());
    a->add_flag("--quiet", o_.quiet, "no progress on standard error");
    a->add_flag("--verbose", o_.verbose, "more detail (verify: every candidate)");
    // The synthetic world (sim:SCENE sources; docs/sim-scenes.md).
    a->add_flag("--scenes", o_.list_scenes, "list the built-in scenes and exit");
    a->add_option("--dump-scene", o_.dump_scene,
                  "print a scene's JSON (a start for your own) and exit")
        ->type_name("NAME");
    a->add_flag("--scene-docs", o_.scene_docs, "print the scene file reference and exit");
    a->add_option_function<unsigned>(
         "--sim-seed", [this](unsigned v) { o_.sim.sim_seed = v; },
         "texture and noise seed of sim: sources (default: the scene's)")
        ->type_name("N")
        ->check(Within<unsigned>(1, 4000000000u, "a seed"));
    a->add_option("--sim-speed", o_.sim.sim_speed, "chair speed (default: the scene's, 0.8)")
        ->type_name("M/S")
        ->check(Positive(3.0, "m/s"));
    a->add_option_function<std::string>(
         "--sim-laser",
         [this](const std::string& v) {
           o_.sim.sim_laser = v == "on"          ? SimLaser::kOn
                              : v == "alternate" ? SimLaser::kAlternate
                                                 : SimLaser::kOff;
         },
         "off | on | alternate (on for odd frames); default off")
        ->type_name("MODE")
        ->check(OneOf({"off", "on", "alternate"}));
    a->add_option("--sim-link", o_.sim.sim_link,
                  "take pan/tilt/laser from a running lintel-sim-devices")
        ->type_name("DIR");
  }

  // Options several commands read, each declared here once and given to the commands that take
  // it (a command that does not read an option refuses it, and says whose it is).
  void Out(CLI::App* a, const char* help) {
    a->add_option("--out", o_.out, help)->type_name("FILE");
  }
  void SaveDir(CLI::App* a) {
    a->add_option("--save-dir", o_.save_dir, "where the composite pictures go")->type_name("DIR");
  }
  void SaveEvery(CLI::App* a) {
    a->add_option("--save-every", o_.save_every, "save a composite every N frames (--save-dir)")
        ->type_name("N")
        ->check(Within(0, 100000000, "frames"));
  }
  void MaxFrames(CLI::App* a) {
    a->add_option("--max-frames", o_.max_frames, "stop after N frames")
        ->type_name("N")
        ->check(Within(0, 100000000, "frames"));
  }
  void Iou(CLI::App* a) {
    a->add_option("--iou", o_.min_iou, "minimum IoU for a match (default 0.3)")
        ->type_name("X")
        ->check(Positive(1.0, "an IoU"));
    a->add_option("--hn-iou", o_.hard_negative_iou,
                  "minimum IoU with a cabinet or fridge box for a hard-negative hit (default 0.1)")
        ->type_name("X")
        ->check(Positive(1.0, "an IoU"));
  }
  void Labels(CLI::App* a) {
    a->add_option("--images", o_.images_dir, "a folder of images")->type_name("DIR");
    a->add_option("--labels", o_.labels_dir,
                  "YOLO labels (DIR, <image stem>.txt) or a video's labels (FILE.jsonl)")
        ->type_name("DIR|FILE");
    a->add_option_function<std::string>(
         "--frames",
         [this](const std::string& v) {
           int first = 0, last = 0;
           if (!ParsePair(v, '-', &first, &last) || first < 0 || last < first)
             Refuse("--frames", "expected A-B, frame numbers from 0 with A <= B, got '" + v + "'");
           o_.frames_first = first;
           o_.frames_last = last;
         },
         "score only frames A to B of a video's labels")
        ->type_name("A-B");
    a->add_option("--stills", o_.stills_file,
                  "a stills labels file (resources/buildings/README.md); its images in --images")
        ->type_name("FILE");
    a->add_option("--suite", o_.suite_file,
                  "several buildings' labelled sets, scored building by building")
        ->type_name("FILE");
    a->add_option("--leave-out", o_.leave_out,
                  "(--suite) the building left out of whatever is trained, and scored")
        ->type_name("BUILDING");
  }
  void Summary(CLI::App* a, const char* help) {
    a->add_option("--summary", o_.summary_file, help)->type_name("FILE");
  }

  void Gui() {
    CLI::App* g = Sub("gui", "the tuning bench (implied without --no-gui)");
    g->add_option_function<std::string>(
         "source",
         [this](const std::string& v) {
           // `lintel walk.mp4`: a viewer takes a plain file (or sim:SCENE) as its source.
           if (o_.source_given)
             throw CLI::ValidationError("unknown argument '" + v +
                                        "' (the source is given already)");
           o_.source = v;
           o_.source_given = true;
         },
         "what to open (as --source; else the last session's)")
        ->type_name("SPEC");
    g->add_option("--frame", o_.start_frame, "start at frame N")
        ->type_name("N")
        ->check(Within(0, 100000000, "a frame number"));
    g->add_option("--theme", o_.theme, "system | light | dark (else the saved choice)")
        ->type_name("NAME")
        ->check(OneOf({"system", "light", "dark"}));
    g->add_flag("--fresh", o_.gui_fresh, "do not restore the last session");
    g->add_option("--layout", o_.layout,
                  "tune | metrics | calibrate | devices | run (View > Layout)")
        ->type_name("NAME")
        ->check(OneOf({"tune", "metrics", "calibrate", "devices", "run"}));
    g->add_option_function<std::string>(
         "--geometry",
         [this](const std::string& v) {
           if (!ParsePair(v, 'x', &o_.window_width, &o_.window_height) || o_.window_width < 640 ||
               o_.window_height < 480)
             Refuse("--geometry", "expected WxH in pixels, at least 640x480, got '" + v + "'");
         },
         "the window's size in pixels, e.g. 1024x700")
        ->type_name("WxH");
    g->add_option("--screenshot", o_.screenshot,
                  "grab the window once the first frame is painted, then exit")
        ->type_name("FILE");
    g->add_flag("--label-mode", o_.label_mode,
                "start in the labelling mode (Edit > Labels lists the keys)");
    g->add_flag("--calibration-demo", o_.calibration_demo,
                "capture the synthetic target at 0.8-4.2 m and fit");
    g->add_option("--devices", o_.devices_tab, "open the device panels on a tab")
        ->type_name("TAB")
        ->check(OneOf({"controller", "glove", "speech", "camera", "packets"}));
    g->add_flag("--sim-devices", o_.sim_devices,
                "start the simulated controller and glove on ptys and connect");
    g->add_option("--run", o_.run_scene, "run mode: the closed loop on sim:SCENE, followed live")
        ->type_name("SCENE");
    g->add_option("--metrics", o_.metrics_spec,
                  "attach a labelled set to the metrics panel (with --labels, --frames)")
        ->type_name("DIR|sim:SCENE|VIDEO");
    g->add_option("--tune-demo", o_.tune_demo,
                  "then tune on it, 3 folds of N evaluations per search")
        ->type_name("N")
        ->check(Within(1, 100000, "evaluations per search"));
    Labels(g);
    MaxFrames(g);
  }

  void Run() {
    CLI::App* r = Sub("run",
                      "detect doorways in a source (the default command); a sim: source is also "
                      "scored against its ground truth");
    Out(r, "JSON lines, one per frame (default: standard output)");
    SaveEvery(r);
    SaveDir(r);
    MaxFrames(r);
    Iou(r);
    r->add_option("--truth", o_.truth_out, "write a sim: source's ground truth as JSON lines")
        ->type_name("FILE");
  }

  void Eval() {
    CLI::App* e = Sub("eval",
                      "score detections against YOLO labels (--images, --labels), a video's "
                      "per-frame labels (--source VIDEO --labels FILE.jsonl) or a sim: source's "
                      "ground truth");
    Labels(e);
    Iou(e);
    Out(e, "per-image JSON lines");
    SaveDir(e);
    SaveEvery(e);
    MaxFrames(e);
    Summary(e, "the totals and the precision-recall curve as JSON");
  }

  void Tune() {
    CLI::App* t = Sub("tune",
                      "search the parameters (CMA-ES) for the best F1, with k-fold "
                      "cross-validation, on --images/--labels or --source sim:SCENE");
    Labels(t);
    Iou(t);
    MaxFrames(t);
    Stride(t);
    t->add_option("--folds", o_.tune_folds, "cross-validation folds (default 5; 1: none)")
        ->type_name("K")
        ->check(Within(1, 100, "folds"));
    t->add_option("--budget", o_.tune_budget, "evaluations per search (default 200)")
        ->type_name("N")
        ->check(Within(1, 1000000, "evaluations"));
    t->add_option("--time-budget", o_.tune_seconds, "stop searching after S seconds in all")
        ->type_name("S")
        ->check(Positive(1e7, "seconds"));
    t->add_option_function<unsigned>(
         "--seed", [this](unsigned v) { o_.tune_seed = v; },
         "random seed of the folds and the search (default 1)")
        ->type_name("N")
        ->check(Within<unsigned>(1, 4000000000u, "a seed"));
    t->add_flag("--tune-threshold", o_.tune_threshold,
                "also choose score.min (F1 at the best threshold)");
    t->add_option_function<std::string>(
         "--tune-keys",
         [this](const std::string& v) {
           std::string item;
           std::stringstream list(v);
           while (std::getline(list, item, ','))
             if (!item.empty()) o_.tune_keys.push_back(item);
         },
         "parameters to search (default: all that the configured methods use)")
        ->type_name("A,B,...");
    t->add_option("--report-dir", o_.report_dir, "where the results go (default ./tune)")
        ->type_name("DIR");
    Split(t);
  }

  void Stride(CLI::App* a) {
    a->add_option("--stride", o_.tune_stride, "every N-th frame of a sim: scene")
        ->type_name("N")
        ->check(Within(1, 100000, "frames"));
  }

  // Judging on items the search or the training never saw: the first part of a building's
  // frames tunes, the rest judges (a user's own building), before and after.
  void Split(CLI::App* a) {
    a->add_option("--split", o_.split,
                  "use the first F of each building's labelled items, judge on the rest "
                  "(before and after)")
        ->type_name("F")
        ->check(Within(0.05, 0.95, "a fraction"));
    a->add_option("--building", o_.own_building,
                  "(--suite with --split) split only this building; the others are all used")
        ->type_name("BUILDING");
  }

  void Train() {
    CLI::App* t = Sub("train",
                      "train the candidate scorer (boosted trees over every jamb pair's "
                      "measurements) on a labelled set; writes a config that carries it");
    Labels(t);
    Iou(t);
    MaxFrames(t);
    Stride(t);
    t->add_option("--trees", o_.train_trees, "boosting rounds (default 100)")
        ->type_name("N")
        ->check(Within(1, 2000, "trees"));
    t->add_option("--ignore-features", o_.train_ignored,
                  "measurements the trees may not use (names as in door_model.json; "
                  "camera: the ones that depend on where the camera is)")
        ->type_name("NAME,...")
        ->delimiter(',');
    t->add_option("--depth", o_.train_depth, "depth of each tree (default 3)")
        ->type_name("D")
        ->check(Within(1, 8, "levels"));
    t->add_option_function<unsigned>(
         "--seed", [this](unsigned v) { o_.tune_seed = v; },
         "random seed of the background sample (default 1)")
        ->type_name("N")
        ->check(Within<unsigned>(1, 4000000000u, "a seed"));
    t->add_option("--report-dir", o_.report_dir,
                  "where the model, its config and the report go (default ./train)")
        ->type_name("DIR");
    Split(t);
  }

  void Sheet() {
    CLI::App* s = Sub("sheet", "contact sheet of every built-in scene (laser off, on, detections)");
    Out(s, "the sheet (PNG or JPEG)");
    Iou(s);
    s->add_option("--sheet-time", o_.sheet_time_s, "the moment shown of each scene")
        ->type_name("S")
        ->check(Positive(600, "seconds"));
  }

  void Check() {
    CLI::App* c =
        Sub("check", "re-run a bookmarks file's frames; exit 4 when one marked correct changed");
    c->add_option("--bookmarks", o_.bookmarks_file, "File > Export bookmarks in the bench")
        ->type_name("FILE");
  }

  void Calibrate() {
    CLI::App* c = Sub("calibrate",
                      "fit the laser range finder (--samples, --sim-distances) or capture a "
                      "sample from the rig (--capture --distance M --append FILE)");
    c->add_option("--samples", o_.samples_file, "measured samples (JSON)")->type_name("FILE");
    c->add_option_function<std::string>(
         "--sim-distances",
         [this](const std::string& v) {
           std::string item;
           std::stringstream list(v);
           while (std::getline(list, item, ',')) {
             double d = 0;
             const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
             if (ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(d))
               Refuse("--sim-distances",
                      "'" + item + "' is not a number (metres, comma separated)");
             o_.sim_distances.push_back(d);
           }
         },
         "capture samples from the synthetic world at these distances")
        ->type_name("M,M,...");
    c->add_option("--save-calibration", o_.save_calibration,
                  "write the fit into CONFIG, only if accepted (exit 4 if not)")
        ->type_name("CONFIG");
    Out(c, "the samples as captured (with --sim-distances)");
    c->add_flag("--capture", o_.capture, "measure a sample from the rig's laser pairs");
    c->add_option("--distance", o_.distance_m,
                  "tape-measured distance, laser to target (with --capture)")
        ->type_name("M")
        ->check(Within(0.3, 10.0, "metres (laser to target)"));
    c->add_option("--append", o_.append_file, "the samples file the capture adds to")
        ->type_name("FILE");
    c->add_flag("--centre", o_.centre,
                "(with --capture) drive the pan/tilt unit ahead and level first; without it a "
                "unit not facing ahead and level refuses the sample");
    c->add_option_function<int>(
         "--pairs",
         [this](int v) {
           o_.capture_pairs = v;
           o_.capture_pairs_given = true;
         },
         "laser pairs per sample (default 5)")
        ->type_name("N")
        ->check(Within(1, 50, "laser pairs"));
    c->add_option_function<std::string>(
         "--columns",
         [this](const std::string& v) {
           int first = 0, last = 0;
           if (!ParsePair(v, '-', &first, &last) || first < 0 || last < first + 19 || last > 639)
             Refuse("--columns",
                    "expected A-B, image columns 0-639 at least 20 wide, got '" + v + "'");
           o_.columns_first = first;
           o_.columns_last = last;
         },
         "the target's image columns (default: the widest flat stripe)")
        ->type_name("A-B");
  }

  void Verify() {
    CLI::App* v = Sub("verify",
                      "laser verification over a sim: scene against its ground truth; exit 4 if "
                      "anything false was verified");
    MaxFrames(v);
  }

  void Loop() {
    CLI::App* l = Sub("loop",
                      "the closed loop as on the chair, in real time: Search, Verify with the "
                      "laser, Notify on the glove (sim: with simulated devices on ptys)");
    l->add_option("--log", o_.log_file, "JSON lines of everything the loop did")->type_name("FILE");
    Summary(l, "the session's summary as JSON");
    l->add_option("--record", o_.record_file, "record the session (replayable)")->type_name("FILE");
    l->add_option("--replay", o_.replay_file, "replay a recording and compare its decisions")
        ->type_name("FILE");
    l->add_option("--duration", o_.duration_s, "stop after S seconds (0: at the source's end)")
        ->type_name("S")
        ->check(Within(0.0, 1e7, "seconds"));
    l->add_flag("--sim-repeat", o_.sim_repeat, "the sim path starts again at its end");
    l->add_option("--sim-fault", o_.sim_faults,
                  "unplug, stall, noise, laser-dead or laser-forge at START s (repeatable)")
        ->type_name("KIND@START[+DURATION]")
        ->allow_extra_args(false);
    l->add_flag("--speech", o_.speech,
                "say verified doorways and safety messages aloud (espeak-ng; as "
                "--set notify.speech=true)");
    l->add_option("--speech-wav", o_.speech_wav, "also write each phrase as DIR/NNNN-Ts.wav")
        ->type_name("DIR");
    l->add_option("--speech-device", o_.speech_device,
                  "the ALSA sound output (default: default; none: no sound, the log and "
                  "--speech-wav only)")
        ->type_name("PCM");
    l->add_option("--speech-phrases", o_.speech_phrases,
                  "a phrase table in another language or wording (docs/speech.md)")
        ->type_name("FILE");
  }

  CliOptions& o_;
  CLI::App app_{"lintel: doorway detection for a semi-autonomous wheelchair", "lintel"};
};

bool IsCommand(const std::string& word) {
  for (const char* c : kCommands)
    if (word == c) return true;
  return false;
}

}  // namespace

std::string UsageText(const std::string& command) {
  CliOptions o;
  Parser p(&o);
  CLI::App* sub = command.empty() ? nullptr : p.command(command);
  return sub ? sub->help() : p.app().help();
}

std::optional<CliOptions> ParseCli(int argc, char** argv, std::string* error) {
  CliOptions o;
  Parser p(&o);
  std::vector<std::string> args(argv + 1, argv + argc);
  // The command word: the first argument that is one and is not an option's value. Without
  // one, `run` is meant (headless) or `gui` (the bench; its help is the whole program's).
  std::string command;
  for (size_t i = 0; i < args.size(); ++i) {
    if (p.TakesValue(args[i])) {
      ++i;
      continue;
    }
    if (IsCommand(args[i]) || (args[i] == "gui" && command.empty())) {
      command = args[i];
      break;
    }
  }
  const auto has = [&](const char* a) {
    return std::find(args.begin(), args.end(), a) != args.end();
  };
  const bool headless = has("--no-gui");
  const bool asks_help = has("--help") || has("-h");
  if (command.empty() && !(asks_help && !headless)) {
    command = headless ? "run" : "gui";
    args.insert(args.begin(), command);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector of arguments reversed
  try {
    p.app().parse(args);
  } catch (const CLI::ExtrasError&) {
    std::vector<std::string> extras = p.app().remaining();
    if (CLI::App* sub = p.command(command))
      for (const std::string& r : sub->remaining()) extras.push_back(r);
    const std::string word = extras.empty() ? "?" : extras.front();
    const std::string where = command == "gui" ? "the bench" : command;
    const std::vector<std::string> owners = p.OwnersOf(word);
    if (!owners.empty()) {
      std::string list;
      for (const std::string& w : owners) list += (list.empty() ? "" : ", ") + w;
      *error = word + " is an option of " + list + ", not of " + where + " (see lintel --no-gui " +
               owners.front() + " --help)";
    } else {
      *error = "unknown argument '" + word + "' (see lintel --help)";
    }
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    *error = e.what();
    return std::nullopt;
  }
  // A headless command is headless with or without --no-gui.
  if (command != "gui" && !command.empty()) o.no_gui = true;
  o.command = command.empty() || command == "gui" ? "run" : command;
  if (o.help) {
    o.help_text = UsageText(command);
    return o;
  }
  if (o.command == "run" && o.save_every > 0 && o.save_dir.empty()) {
    *error = "--save-every needs --save-dir";
    return std::nullopt;
  }
  const bool sim_eval = o.source.rfind("sim:", 0) == 0 && o.images_dir.empty();
  // A video (or recording) scored against a video labels file: --source with --labels FILE.
  const bool video_eval =
      o.images_dir.empty() && !o.labels_dir.empty() && o.source_given && !sim_eval;
  const bool exits_early = o.dump_config || !o.save_config.empty();
  const bool suite_or_stills =
      !o.suite_file.empty() || (!o.stills_file.empty() && !o.images_dir.empty());
  if (o.command == "eval" && !exits_early && !sim_eval && !video_eval && !suite_or_stills &&
      (o.images_dir.empty() || o.labels_dir.empty())) {
    *error =
        "eval needs --images DIR and --labels DIR, --source VIDEO and --labels FILE.jsonl, "
        "--stills FILE and --images DIR, --suite FILE, or --source sim:SCENE";
    return std::nullopt;
  }
  if (!o.leave_out.empty() && o.suite_file.empty()) {
    *error = "--leave-out names a building of a --suite";
    return std::nullopt;
  }
  if ((o.command == "tune" || o.command == "train") && !exits_early && !sim_eval && !video_eval &&
      !suite_or_stills && (o.images_dir.empty() || o.labels_dir.empty())) {
    *error = o.command +
             " needs --images DIR and --labels DIR, --source VIDEO and --labels FILE.jsonl, "
             "--stills FILE and --images DIR, --suite FILE, or --source sim:SCENE";
    return std::nullopt;
  }
  if (!o.own_building.empty() && (o.suite_file.empty() || o.split <= 0)) {
    *error = "--building names the building of a --suite that --split splits";
    return std::nullopt;
  }
  if (o.split > 0 && !o.leave_out.empty()) {
    *error = "--split and --leave-out are two ways to judge: choose one";
    return std::nullopt;
  }
  if (o.command == "train" && o.report_dir == "tune") o.report_dir = "train";
  if (o.command == "check" && !exits_early && o.bookmarks_file.empty()) {
    *error = "check needs --bookmarks FILE";
    return std::nullopt;
  }
  if (o.command == "calibrate" && !exits_early && o.capture) {
    if (o.distance_m <= 0 || o.append_file.empty()) {
      *error =
          "calibrate --capture needs --distance M (the tape-measured distance) and --append FILE";
      return std::nullopt;
    }
    // The samples file names its frames (FILE.frames/...) inside itself: a name that is not
    // UTF-8 could be written but never read back, so it is refused before the laser is used.
    if (!IsValidUtf8(o.append_file)) {
      *error = "--append " + Utf8Safe(o.append_file) +
               ": the file name is not valid UTF-8 (its frames are named inside the file); "
               "choose another name";
      return std::nullopt;
    }
  } else if (o.command == "calibrate" && !exits_early && o.samples_file.empty() &&
             o.sim_distances.empty()) {
    *error =
        "calibrate needs --samples FILE, --sim-distances LIST or --capture --distance M --append "
        "FILE";
    return std::nullopt;
  }
  if (o.command == "sheet" && !exits_early && o.out.empty()) {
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
