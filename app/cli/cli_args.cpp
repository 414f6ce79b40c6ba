// Each command's options, declared once with their value's name, range and unit (CLI11), and
// what they must say together.
#include "app/cli/cli_args.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/util/utf8.h"

namespace lintel {
namespace {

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

}  // namespace

void CheckPathNames(CLI::App* app) {
  for (CLI::Option* opt : app->get_options())
    if (IsPathType(opt->get_type_name())) opt->check(PathName());
  for (CLI::App* sub : app->get_subcommands({})) CheckPathNames(sub);
}

void GlobalArgs::Declare(CLI::App* a) {
  a->add_flag("-h,--help", help, "print this help (or a command's, after it) and exit");
  a->add_flag("--version", version, "print the version and exit");
  a->add_flag("--no-gui", no_gui, "run headless: the runner instead of the bench");
  a->add_option("--config", config_file, "JSON config (as the bench exports it)")
      ->type_name("FILE");
  a->add_option("--preset", preset, "default | thesis: the base the config file and --set apply to")
      ->type_name("NAME")
      ->check(OneOf({"default", "thesis"}));
  a->add_option("--set", overrides, "override one parameter; repeatable (docs/parameters.md)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  a->add_option_function<std::string>(
       "--frame-fit",
       [this](const std::string& v) {
         const auto fit = FrameFitFromString(v);
         if (!fit) Refuse("--frame-fit", "expected stretch, fit or native, got '" + v + "'");
         frame_fit = *fit;
       },
       "fit | stretch | native: how inputs reach 640x480 (default fit: aspect ratio kept)")
      ->type_name("MODE");
  a->add_flag("--dump-config", dump_config, "print the effective configuration and exit");
  a->add_option("--save-config", save_config,
                "write the effective configuration (atomically) and exit")
      ->type_name("FILE");
  a->add_flag("--param-docs", param_docs, "print the parameter reference and exit");
  a->add_option_function<std::string>(
       "--source",
       [this](const std::string& v) {
         source = v;
         source_given = true;
       },
       "video, image, folder, recording (.rec), v4l2:/dev/videoN or sim:SCENE (default "
       "sim:corridor)")
      ->type_name("SPEC")
      ->check(PathName());
  a->add_flag("--quiet", quiet, "no progress on standard error");
  a->add_flag("--verbose", verbose, "more detail (verify: every candidate)");
  // The synthetic world (sim:SCENE sources; docs/sim-scenes.md).
  a->add_flag("--scenes", list_scenes, "list the built-in scenes and exit");
  a->add_option("--dump-scene", dump_scene, "print a scene's JSON (a start for your own) and exit")
      ->type_name("NAME");
  a->add_flag("--scene-docs", scene_docs, "print the scene file reference and exit");
  a->add_option_function<unsigned>(
       "--sim-seed", [this](unsigned v) { sim.sim_seed = v; },
       "texture and noise seed of sim: sources (default: the scene's)")
      ->type_name("N")
      ->check(Within<unsigned>(1, 4000000000u, "a seed"));
  a->add_option("--sim-speed", sim.sim_speed, "chair speed (default: the scene's, 0.8)")
      ->type_name("M/S")
      ->check(Positive(3.0, "m/s"));
  a->add_option_function<std::string>(
       "--sim-laser",
       [this](const std::string& v) {
         sim.sim_laser = v == "on"          ? SimLaser::kOn
                         : v == "alternate" ? SimLaser::kAlternate
                                            : SimLaser::kOff;
       },
       "off | on | alternate (on for odd frames); default off")
      ->type_name("MODE")
      ->check(OneOf({"off", "on", "alternate"}));
  a->add_option("--sim-link", sim.sim_link, "take pan/tilt/laser from a running lintel-sim-devices")
      ->type_name("DIR");
}

// The groups several commands read, each declared here once.
namespace {

void DeclareOut(CLI::App* a, std::string* out, const char* help) {
  a->add_option("--out", *out, help)->type_name("FILE");
}
void DeclarePictures(CLI::App* a, OutputArgs* o) {
  a->add_option("--save-dir", o->save_dir, "where the composite pictures go")->type_name("DIR");
  a->add_option("--save-every", o->save_every, "save a composite every N frames (--save-dir)")
      ->type_name("N")
      ->check(Within(0, 100000000, "frames"));
}
void DeclareMaxFrames(CLI::App* a, int* max_frames) {
  a->add_option("--max-frames", *max_frames, "stop after N frames")
      ->type_name("N")
      ->check(Within(0, 100000000, "frames"));
}
void DeclareSummary(CLI::App* a, std::string* file, const char* help) {
  a->add_option("--summary", *file, help)->type_name("FILE");
}
void DeclareSeed(CLI::App* a, unsigned* seed, const char* help) {
  a->add_option_function<unsigned>(
       "--seed", [seed](unsigned v) { *seed = v; }, help)
      ->type_name("N")
      ->check(Within<unsigned>(1, 4000000000u, "a seed"));
}

}  // namespace

void IouArgs::Declare(CLI::App* a) {
  a->add_option("--iou", min_iou, "minimum IoU for a match (default 0.3)")
      ->type_name("X")
      ->check(Positive(1.0, "an IoU"));
  a->add_option("--hn-iou", hard_negative_iou,
                "minimum IoU with a cabinet or fridge box for a hard-negative hit (default 0.1)")
      ->type_name("X")
      ->check(Positive(1.0, "an IoU"));
}

void LabelledArgs::Declare(CLI::App* a) {
  a->add_option("--images", images_dir, "a folder of images")->type_name("DIR");
  a->add_option("--labels", labels_dir,
                "YOLO labels (DIR, <image stem>.txt) or a video's labels (FILE.jsonl)")
      ->type_name("DIR|FILE");
  a->add_option_function<std::string>(
       "--frames",
       [this](const std::string& v) {
         int first = 0, last = 0;
         if (!ParsePair(v, '-', &first, &last) || first < 0 || last < first)
           Refuse("--frames", "expected A-B, frame numbers from 0 with A <= B, got '" + v + "'");
         frames_first = first;
         frames_last = last;
       },
       "score only frames A to B of a video's labels")
      ->type_name("A-B");
  a->add_option("--stills", stills_file,
                "a stills labels file (resources/buildings/README.md); its images in --images")
      ->type_name("FILE");
  a->add_option("--suite", suite_file,
                "several buildings' labelled sets, scored building by building")
      ->type_name("FILE");
  a->add_option("--leave-out", leave_out,
                "(--suite) the building left out of whatever is trained, and scored")
      ->type_name("BUILDING");
}

bool LabelledArgs::SimSet(const GlobalArgs& g) const {
  return g.source.rfind("sim:", 0) == 0 && images_dir.empty();
}
// A video (or recording) scored against a video labels file: --source with --labels FILE.
bool LabelledArgs::VideoSet(const GlobalArgs& g) const {
  return images_dir.empty() && !labels_dir.empty() && g.source_given && !SimSet(g);
}
bool LabelledArgs::SuiteOrStills() const {
  return !suite_file.empty() || (!stills_file.empty() && !images_dir.empty());
}

std::string LabelledArgs::Check(const GlobalArgs& g, const std::string& command) const {
  if (!leave_out.empty() && suite_file.empty()) return "--leave-out names a building of a --suite";
  if (g.ExitsEarly() || SimSet(g) || VideoSet(g) || SuiteOrStills() ||
      (!images_dir.empty() && !labels_dir.empty()))
    return {};
  return command +
         " needs --images DIR and --labels DIR, --source VIDEO and --labels FILE.jsonl, "
         "--stills FILE and --images DIR, --suite FILE, or --source sim:SCENE";
}

void SplitArgs::Declare(CLI::App* a) {
  a->add_option("--stride", stride, "every N-th frame of a sim: scene")
      ->type_name("N")
      ->check(Within(1, 100000, "frames"));
  a->add_option("--split", split,
                "use the first F of each building's labelled items, judge on the rest "
                "(before and after)")
      ->type_name("F")
      ->check(Within(0.05, 0.95, "a fraction"));
  a->add_option("--building", own_building,
                "(--suite with --split) split only this building; the others are all used")
      ->type_name("BUILDING");
}

std::string SplitArgs::Check(const LabelledArgs& l) const {
  if (!own_building.empty() && (l.suite_file.empty() || split <= 0))
    return "--building names the building of a --suite that --split splits";
  if (split > 0 && !l.leave_out.empty())
    return "--split and --leave-out are two ways to judge: choose one";
  return {};
}

void RunArgs::Declare(CLI::App* r) {
  DeclareOut(r, &out, "JSON lines, one per frame (default: standard output)");
  DeclarePictures(r, this);
  DeclareMaxFrames(r, &max_frames);
  IouArgs::Declare(r);
  r->add_option("--truth", truth_out, "write a sim: source's ground truth as JSON lines")
      ->type_name("FILE");
}

std::string RunArgs::Check() const {
  if (save_every > 0 && save_dir.empty()) return "--save-every needs --save-dir";
  return {};
}

void EvalArgs::Declare(CLI::App* e) {
  LabelledArgs::Declare(e);
  IouArgs::Declare(e);
  DeclareOut(e, &out, "per-image JSON lines");
  DeclarePictures(e, this);
  DeclareMaxFrames(e, &max_frames);
  DeclareSummary(e, &summary_file, "the totals and the precision-recall curve as JSON");
}

std::string EvalArgs::Check() const { return LabelledArgs::Check(*this, "eval"); }

void TuneArgs::Declare(CLI::App* t) {
  LabelledArgs::Declare(t);
  IouArgs::Declare(t);
  DeclareMaxFrames(t, &max_frames);
  t->add_option("--folds", folds, "cross-validation folds (default 5; 1: none)")
      ->type_name("K")
      ->check(Within(1, 100, "folds"));
  t->add_option("--budget", budget, "evaluations per search (default 200)")
      ->type_name("N")
      ->check(Within(1, 1000000, "evaluations"));
  t->add_option("--time-budget", seconds, "stop searching after S seconds in all")
      ->type_name("S")
      ->check(Positive(1e7, "seconds"));
  DeclareSeed(t, &seed, "random seed of the folds and the search (default 1)");
  t->add_flag("--tune-threshold", tune_threshold,
              "also choose score.min (F1 at the best threshold)");
  t->add_option_function<std::string>(
       "--tune-keys",
       [this](const std::string& v) {
         std::string item;
         std::stringstream list(v);
         while (std::getline(list, item, ','))
           if (!item.empty()) keys.push_back(item);
       },
       "parameters to search (default: all that the configured methods use)")
      ->type_name("A,B,...");
  t->add_option("--report-dir", report_dir, "where the results go (default ./tune)")
      ->type_name("DIR");
  SplitArgs::Declare(t);
}

std::string TuneArgs::Check() const {
  if (std::string e = LabelledArgs::Check(*this, "tune"); !e.empty()) return e;
  return SplitArgs::Check(*this);
}

void TrainArgs::Declare(CLI::App* t) {
  LabelledArgs::Declare(t);
  IouArgs::Declare(t);
  DeclareMaxFrames(t, &max_frames);
  t->add_option("--trees", trees, "boosting rounds (default 100)")
      ->type_name("N")
      ->check(Within(1, 2000, "trees"));
  t->add_option("--ignore-features", ignored,
                "measurements the trees may not use (names as in door_model.json; "
                "camera: the ones that depend on where the camera is)")
      ->type_name("NAME,...")
      ->delimiter(',');
  t->add_option("--depth", depth, "depth of each tree (default 3)")
      ->type_name("D")
      ->check(Within(1, 8, "levels"));
  DeclareSeed(t, &seed, "random seed of the background sample (default 1)");
  t->add_option("--report-dir", report_dir,
                "where the model, its config and the report go (default ./train)")
      ->type_name("DIR");
  SplitArgs::Declare(t);
}

std::string TrainArgs::Check() const {
  if (std::string e = LabelledArgs::Check(*this, "train"); !e.empty()) return e;
  return SplitArgs::Check(*this);
}

void SheetArgs::Declare(CLI::App* s) {
  DeclareOut(s, &out, "the sheet (PNG or JPEG)");
  IouArgs::Declare(s);
  s->add_option("--sheet-time", sheet_time_s, "the moment shown of each scene")
      ->type_name("S")
      ->check(Positive(600, "seconds"));
}

std::string SheetArgs::Check() const {
  return !ExitsEarly() && out.empty() ? "sheet needs --out FILE.png" : "";
}

void CheckArgs::Declare(CLI::App* c) {
  c->add_option("--bookmarks", bookmarks_file, "File > Export bookmarks in the bench")
      ->type_name("FILE");
}

std::string CheckArgs::Check() const {
  return !ExitsEarly() && bookmarks_file.empty() ? "check needs --bookmarks FILE" : "";
}

void CalibrateArgs::Declare(CLI::App* c) {
  c->add_option("--samples", samples_file, "measured samples (JSON)")->type_name("FILE");
  c->add_option_function<std::string>(
       "--sim-distances",
       [this](const std::string& v) {
         std::string item;
         std::stringstream list(v);
         while (std::getline(list, item, ',')) {
           double d = 0;
           const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
           if (ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(d))
             Refuse("--sim-distances", "'" + item + "' is not a number (metres, comma separated)");
           sim_distances.push_back(d);
         }
       },
       "capture samples from the synthetic world at these distances")
      ->type_name("M,M,...");
  c->add_option("--save-calibration", save_calibration,
                "write the fit into CONFIG, only if accepted (exit 4 if not)")
      ->type_name("CONFIG");
  DeclareOut(c, &out, "the samples as captured (with --sim-distances)");
  c->add_flag("--capture", capture, "measure a sample from the rig's laser pairs");
  c->add_option("--distance", distance_m,
                "tape-measured distance, laser to target (with --capture)")
      ->type_name("M")
      ->check(Within(0.3, 10.0, "metres (laser to target)"));
  c->add_option("--append", append_file, "the samples file the capture adds to")->type_name("FILE");
  c->add_flag("--centre", centre,
              "(with --capture) drive the pan/tilt unit ahead and level first; without it a "
              "unit not facing ahead and level refuses the sample");
  c->add_option_function<int>(
       "--pairs",
       [this](int v) {
         capture_pairs = v;
         capture_pairs_given = true;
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
         columns_first = first;
         columns_last = last;
       },
       "the target's image columns (default: the widest flat stripe)")
      ->type_name("A-B");
}

std::string CalibrateArgs::Check() const {
  if (ExitsEarly()) return {};
  if (capture) {
    if (distance_m <= 0 || append_file.empty())
      return "calibrate --capture needs --distance M (the tape-measured distance) and --append "
             "FILE";
    // The samples file names its frames (FILE.frames/...) inside itself: a name that is not
    // UTF-8 could be written but never read back, so it is refused before the laser is used.
    if (!IsValidUtf8(append_file))
      return "--append " + Utf8Safe(append_file) +
             ": the file name is not valid UTF-8 (its frames are named inside the file); "
             "choose another name";
    return {};
  }
  if (samples_file.empty() && sim_distances.empty())
    return "calibrate needs --samples FILE, --sim-distances LIST or --capture --distance M "
           "--append FILE";
  return {};
}

void VerifyArgs::Declare(CLI::App* v) { DeclareMaxFrames(v, &max_frames); }

void LoopArgs::Declare(CLI::App* l) {
  l->add_option("--log", log_file, "JSON lines of everything the loop did")->type_name("FILE");
  DeclareSummary(l, &summary_file, "the session's summary as JSON");
  l->add_option("--record", record_file, "record the session (replayable)")->type_name("FILE");
  l->add_option("--replay", replay_file, "replay a recording and compare its decisions")
      ->type_name("FILE");
  l->add_option("--duration", duration_s, "stop after S seconds (0: at the source's end)")
      ->type_name("S")
      ->check(Within(0.0, 1e7, "seconds"));
  l->add_flag("--sim-repeat", sim_repeat, "the sim path starts again at its end");
  l->add_option("--sim-fault", sim_faults,
                "unplug, stall, noise, laser-dead or laser-forge at START s (repeatable)")
      ->type_name("KIND@START[+DURATION]")
      ->allow_extra_args(false);
  l->add_flag("--speech", speech,
              "say verified doorways and safety messages aloud (espeak-ng; as "
              "--set notify.speech=true)");
  l->add_option("--speech-wav", speech_wav, "also write each phrase as DIR/NNNN-Ts.wav")
      ->type_name("DIR");
  l->add_option("--speech-device", speech_device,
                "the ALSA sound output (default: default; none: no sound, the log and "
                "--speech-wav only)")
      ->type_name("PCM");
  l->add_option("--speech-phrases", speech_phrases,
                "a phrase table in another language or wording (docs/speech.md)")
      ->type_name("FILE");
}

void GuiArgs::Declare(CLI::App* g, GlobalArgs* global) {
  g->add_option_function<std::string>(
       "source",
       [global](const std::string& v) {
         // `lintel walk.mp4`: a viewer takes a plain file (or sim:SCENE) as its source.
         if (global->source_given)
           throw CLI::ValidationError("unknown argument '" + v + "' (the source is given already)");
         global->source = v;
         global->source_given = true;
       },
       "what to open (as --source; else the last session's)")
      ->type_name("SPEC");
  g->add_option("--frame", start_frame, "start at frame N")
      ->type_name("N")
      ->check(Within(0, 100000000, "a frame number"));
  g->add_option("--theme", theme, "system | light | dark (else the saved choice)")
      ->type_name("NAME")
      ->check(OneOf({"system", "light", "dark"}));
  g->add_flag("--fresh", gui_fresh, "do not restore the last session");
  g->add_option("--layout", layout, "tune | metrics | calibrate | devices | run (View > Layout)")
      ->type_name("NAME")
      ->check(OneOf({"tune", "metrics", "calibrate", "devices", "run"}));
  g->add_option_function<std::string>(
       "--geometry",
       [this](const std::string& v) {
         if (!ParsePair(v, 'x', &window_width, &window_height) || window_width < 640 ||
             window_height < 480)
           Refuse("--geometry", "expected WxH in pixels, at least 640x480, got '" + v + "'");
       },
       "the window's size in pixels, e.g. 1024x700")
      ->type_name("WxH");
  g->add_option("--screenshot", screenshot,
                "grab the window once the first frame is painted, then exit")
      ->type_name("FILE");
  g->add_flag("--label-mode", label_mode,
              "start in the labelling mode (Edit > Labels lists the keys)");
  g->add_flag("--calibration-demo", calibration_demo,
              "capture the synthetic target at 0.8-4.2 m and fit");
  g->add_option("--devices", devices_tab, "open the device panels on a tab")
      ->type_name("TAB")
      ->check(OneOf({"controller", "glove", "speech", "camera", "packets"}));
  g->add_flag("--sim-devices", sim_devices,
              "start the simulated controller and glove on ptys and connect");
  g->add_option("--run", run_scene, "run mode: the closed loop on sim:SCENE, followed live")
      ->type_name("SCENE");
  g->add_option("--metrics", metrics_spec,
                "attach a labelled set to the metrics panel (with --labels, --frames)")
      ->type_name("DIR|sim:SCENE|VIDEO");
  g->add_option("--tune-demo", tune_demo, "then tune on it, 3 folds of N evaluations per search")
      ->type_name("N")
      ->check(Within(1, 100000, "evaluations per search"));
  LabelledArgs::Declare(g);
  DeclareMaxFrames(g, &max_frames);
}

}  // namespace lintel
