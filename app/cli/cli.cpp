// argv parsing for the bench and the headless runner, with CLI11, from the table of commands:
// every option declared once by the command that reads it, the help generated from the
// declarations, the chosen command's own checks, and the command to run.
#include "app/cli/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>

#include "app/cli/commands.h"
#include "core/params/param_table.h"

namespace lintel {
namespace {

class Parser {
 public:
  explicit Parser(CommandTable& table) : table_(table) {
    app_.set_help_flag();  // help is ours: the right command's text, then exit 0
    app_.get_formatter()->column_width(32);
    app_.require_subcommand(0, 1);
    global_.Declare(&app_);
    for (auto& c : table_) {
      CLI::App* sub = app_.add_subcommand(c->Name(), c->Help());
      sub->fallthrough();  // the global options may follow the command word
      sub->set_help_flag();
      sub->add_flag("-h,--help", global_.help, "this command's options");
      c->Declare(sub, &global_);
    }
    CheckPathNames(&app_);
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
  GlobalArgs& global() { return global_; }
  CLI::App* sub(const std::string& name) {
    for (CLI::App* s : app_.get_subcommands([](CLI::App*) { return true; }))
      if (s->get_name() == name) return s;
    return nullptr;
  }
  Command* command(const std::string& name) {
    for (auto& c : table_)
      if (name == c->Name()) return c.get();
    return nullptr;
  }

  // The commands whose declarations have `flag` (for "--budget is an option of tune").
  std::vector<std::string> OwnersOf(const std::string& flag) {
    std::vector<std::string> owners;
    for (CLI::App* s : app_.get_subcommands([](CLI::App*) { return true; }))
      if (s->get_option_no_throw(flag)) owners.push_back(s->get_name());
    return owners;
  }

  // Whether `token` is an option (of any command) that takes a value after it.
  bool TakesValue(const std::string& token) {
    if (token.rfind("--", 0) != 0 || token.find('=') != std::string::npos) return false;
    if (const CLI::Option* opt = app_.get_option_no_throw(token))
      return opt->get_expected_min() > 0;
    for (CLI::App* s : app_.get_subcommands([](CLI::App*) { return true; }))
      if (const CLI::Option* opt = s->get_option_no_throw(token))
        return opt->get_expected_min() > 0;
    return false;
  }

 private:
  CommandTable& table_;
  GlobalArgs global_;
  CLI::App app_{"lintel: doorway detection for a semi-autonomous wheelchair", "lintel"};
};

// The first argument that is a command word and not an option's value; "" when none is.
std::string CommandWord(Parser& p, const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (p.TakesValue(args[i])) {
      ++i;
      continue;
    }
    if (p.command(args[i])) return args[i];
  }
  return {};
}

std::string ExtrasError(Parser& p, const std::string& command) {
  std::vector<std::string> extras = p.app().remaining();
  if (CLI::App* sub = p.sub(command))
    for (const std::string& r : sub->remaining()) extras.push_back(r);
  const std::string word = extras.empty() ? "?" : extras.front();
  const std::string where = command == "gui" ? "the bench" : command;
  const std::vector<std::string> owners = p.OwnersOf(word);
  if (owners.empty()) return "unknown argument '" + word + "' (see lintel --help)";
  std::string list;
  for (const std::string& w : owners) list += (list.empty() ? "" : ", ") + w;
  return word + " is an option of " + list + ", not of " + where + " (see lintel --no-gui " +
         owners.front() + " --help)";
}

}  // namespace

CommandTable MakeCommands(std::function<int(const GuiArgs&, const Config&)> run_gui) {
  CommandTable t;
  t.push_back(std::make_unique<CommandOf<GuiArgs>>(
      "gui", "the tuning bench (implied without --no-gui)", std::move(run_gui)));
  t.push_back(std::make_unique<CommandOf<RunArgs>>(
      "run",
      "detect doorways in a source (the default command); a sim: source is also scored against "
      "its ground truth",
      RunDetect));
  t.push_back(std::make_unique<CommandOf<EvalArgs>>(
      "eval",
      "score detections against YOLO labels (--images, --labels), a video's per-frame labels "
      "(--source VIDEO --labels FILE.jsonl) or a sim: source's ground truth",
      RunEval));
  t.push_back(std::make_unique<CommandOf<TuneArgs>>(
      "tune",
      "search the parameters (CMA-ES) for the best F1, with k-fold cross-validation, on "
      "--images/--labels or --source sim:SCENE",
      RunTune));
  t.push_back(std::make_unique<CommandOf<TrainArgs>>(
      "train",
      "train the candidate scorer (boosted trees over every jamb pair's measurements) on a "
      "labelled set; writes a config that carries it",
      RunTrain));
  t.push_back(std::make_unique<CommandOf<SheetArgs>>(
      "sheet", "contact sheet of every built-in scene (laser off, on, detections)", RunSheet));
  t.push_back(std::make_unique<CommandOf<CheckArgs>>(
      "check", "re-run a bookmarks file's frames; exit 4 when one marked correct changed",
      RunCheck));
  t.push_back(std::make_unique<CommandOf<CalibrateArgs>>(
      "calibrate",
      "fit the laser range finder (--samples, --sim-distances) or capture a sample from the "
      "rig (--capture --distance M --append FILE)",
      RunCalibrate));
  t.push_back(std::make_unique<CommandOf<VerifyArgs>>(
      "verify",
      "laser verification over a sim: scene against its ground truth; exit 4 if anything false "
      "was verified",
      RunVerify));
  t.push_back(std::make_unique<CommandOf<LoopArgs>>(
      "loop",
      "the closed loop as on the chair, in real time: Search, Verify with the laser, Notify on "
      "the glove (sim: with simulated devices on ptys)",
      RunLoop));
  return t;
}

std::optional<ParsedCli> ParseCli(int argc, char** argv, CommandTable& table, std::string* error) {
  Parser p(table);
  std::vector<std::string> args(argv + 1, argv + argc);
  // Without a command word, `run` is meant (headless) or `gui` (the bench; its help is the
  // whole program's).
  std::string word = CommandWord(p, args);
  const auto has = [&](const char* a) {
    return std::find(args.begin(), args.end(), a) != args.end();
  };
  const bool headless = has("--no-gui");
  const bool asks_help = has("--help") || has("-h");
  if (word.empty() && !(asks_help && !headless)) {
    word = headless ? "run" : "gui";
    args.insert(args.begin(), word);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector of arguments reversed
  try {
    p.app().parse(args);
  } catch (const CLI::ExtrasError&) {
    *error = ExtrasError(p, word);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    *error = e.what();
    return std::nullopt;
  }
  ParsedCli out;
  out.global = p.global();
  // A headless command is headless with or without --no-gui.
  if (!word.empty() && word != "gui") out.global.no_gui = true;
  out.command = p.command(word.empty() ? "gui" : word);
  if (out.global.help) {
    CLI::App* sub = word.empty() ? nullptr : p.sub(word);
    out.help_text = sub ? sub->help() : p.app().help();
    return out;
  }
  out.command->Global() = out.global;
  if (std::string e = out.command->Check(); !e.empty()) {
    *error = e;
    return std::nullopt;
  }
  return out;
}

std::optional<Config> ResolveConfig(const GlobalArgs& o, std::vector<std::string>* errors) {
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
