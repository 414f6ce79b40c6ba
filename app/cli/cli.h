// The command line of the bench and the headless runner, parsed without any Qt: a table of
// commands (as COLMAP's exe/colmap.cc), each with its own arguments struct (cli_args.h) that
// declares its options and checks them, and the function that runs it. `--help`, validation
// and dispatch all come from the table.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "core/config/config.h"

namespace lintel {

class Command {
 public:
  virtual ~Command() = default;
  virtual const char* Name() const = 0;
  virtual const char* Help() const = 0;
  // The command's own options, on its CLI11 sub-command; `global` takes what a command's
  // option sets for all (the bench's positional source).
  virtual void Declare(CLI::App* app, GlobalArgs* global) = 0;
  // Where the parsed global options are copied before Check and Run.
  virtual GlobalArgs& Global() = 0;
  virtual std::string Check() const = 0;  // "" when the options are fine together
  virtual int Run(const Config& config) const = 0;
};

template <typename Args>
class CommandOf final : public Command {
 public:
  using RunFn = std::function<int(const Args&, const Config&)>;
  CommandOf(const char* name, const char* help, RunFn run)
      : name_(name), help_(help), run_(std::move(run)) {}
  const char* Name() const override { return name_; }
  const char* Help() const override { return help_; }
  void Declare(CLI::App* app, GlobalArgs* global) override {
    if constexpr (requires(Args a) { a.Declare(app, global); })
      args_.Declare(app, global);
    else
      args_.Declare(app);
  }
  GlobalArgs& Global() override { return args_; }
  std::string Check() const override { return args_.Check(); }
  int Run(const Config& config) const override { return run_(args_, config); }
  const Args& args() const { return args_; }

 private:
  const char* name_;
  const char* help_;
  RunFn run_;
  Args args_;
};

using CommandTable = std::vector<std::unique_ptr<Command>>;

// Every command, in the order of `lintel --help`: the bench's first (run by `run_gui`: the GUI
// target's, or the headless build's stand-in), then the headless ones (run the default).
CommandTable MakeCommands(std::function<int(const GuiArgs&, const Config&)> run_gui);

struct ParsedCli {
  GlobalArgs global;
  Command* command = nullptr;  // of the table; its Global() holds `global`
  std::string help_text;       // with --help: the help of the command it followed
};

// Parses argv against `table`; nullopt with *error set on a bad command line.
std::optional<ParsedCli> ParseCli(int argc, char** argv, CommandTable& table, std::string* error);

// Preset, then the config file (which may name its own preset), then each --set.
std::optional<Config> ResolveConfig(const GlobalArgs& options, std::vector<std::string>* errors);

}  // namespace lintel
