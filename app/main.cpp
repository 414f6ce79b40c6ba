// lintel: the tuning bench (GUI) and, with --no-gui, the headless runner.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/gui/gui_main.h"
#include "core/config/config.h"
#include "core/params/param_table.h"
#include "core/sim/scene_json.h"
#include "core/util/error.h"

#ifndef LINTEL_VERSION
#define LINTEL_VERSION "0.0.0"
#endif

namespace {

// Reports and dumps go to standard output; a full disk (or /dev/full) there is a failed
// write like any other: said, and exit 2, not 0. A reader that went away (`| head`) is an
// interruption: 130, as documented.
int CheckedStdout(int code) {
  errno = 0;
  std::cout.flush();
  const bool bad = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
  if (!bad) return code;
  const int e = errno;
  if (e == EPIPE || lintel::InterruptRequested())
    return code == lintel::kExitOk ? lintel::kExitInterrupted : code;
  std::cerr << "lintel: standard output: write failed"
            << (e ? std::string(": ") + std::strerror(e) : std::string()) << "\n";
  return code == lintel::kExitOk ? lintel::kExitCannotOpen : code;
}

int Headless(const lintel::ParsedCli& parsed, const lintel::CommandTable& table) {
  const lintel::GlobalArgs& options = parsed.global;
  std::vector<std::string> errors;
  const auto config = lintel::ResolveConfig(options, &errors);
  if (!config) {
    for (const std::string& e : errors) std::cerr << "lintel: " << e << "\n";
    std::cerr << "lintel: configuration refused; nothing was run\n";
    return lintel::kExitUsage;
  }
  if (options.dump_config) {
    std::cout << lintel::ConfigToJson(*config);
    return lintel::kExitOk;
  }
  if (!options.save_config.empty()) {
    std::string error;
    if (!lintel::SaveConfigFile(options.save_config, *config, &error)) {
      std::cerr << "lintel: " << error << "\n";
      return lintel::kExitCannotOpen;
    }
    return lintel::kExitOk;
  }
  // `lintel gui --no-gui` means the runner, as `lintel --no-gui` does.
  lintel::Command* command = parsed.command;
  if (std::string(command->Name()) == "gui") {
    for (const auto& c : table)
      if (std::string(c->Name()) == "run") command = c.get();
    command->Global() = options;
  }
  return command->Run(*config);
}

}  // namespace

int main(int argc, char** argv) {
  lintel::CommandTable table =
      lintel::MakeCommands([argc, argv](const lintel::GuiArgs& args, const lintel::Config& config) {
        return lintel::RunGui(argc, argv, args, &config);
      });
  std::string error;
  const auto parsed = lintel::ParseCli(argc, argv, table, &error);
  if (!parsed) {
    std::cerr << "lintel: " << error << "\n";
    return lintel::kExitUsage;
  }
  const lintel::GlobalArgs& options = parsed->global;
  if (options.help) {
    std::cout << parsed->help_text;
    return CheckedStdout(lintel::kExitOk);
  }
  if (options.param_docs) {
    std::cout << lintel::ParamDocs();
    return CheckedStdout(lintel::kExitOk);
  }
  if (options.scene_docs) {
    std::cout << lintel::sim::SceneDocs();
    return CheckedStdout(lintel::kExitOk);
  }
  if (options.list_scenes) {
    for (const std::string& name : lintel::sim::BuiltinSceneNames())
      std::cout << name << "\t" << lintel::sim::BuiltinScene(name)->description << "\n";
    return CheckedStdout(lintel::kExitOk);
  }
  if (!options.dump_scene.empty()) {
    const lintel::sim::SceneLoad load = lintel::sim::ResolveScene(options.dump_scene);
    if (!load.scene) {
      for (const std::string& e : load.errors) std::cerr << "lintel: " << e << "\n";
      return lintel::kExitUsage;
    }
    std::cout << lintel::sim::SceneToJson(*load.scene);
    return CheckedStdout(lintel::kExitOk);
  }
  if (options.version) {
    std::cout << "lintel " << LINTEL_VERSION << "\n";
    return CheckedStdout(lintel::kExitOk);
  }
  if (!options.no_gui) {
    std::vector<std::string> errors;
    const auto config = lintel::ResolveConfig(options, &errors);
    if (!config) {
      for (const std::string& e : errors) std::cerr << "lintel: " << e << "\n";
      return lintel::kExitUsage;
    }
    return parsed->command->Run(*config);
  }
  int code;
  try {
    code = Headless(*parsed, table);
  } catch (const std::exception& e) {  // broken invariants end here, with a message
    std::cerr << "lintel: internal error: " << e.what() << "\n";
    return 70;
  }
  return CheckedStdout(code);
}
