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

int Headless(const lintel::CliOptions& options) {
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
  if (options.command == "eval") return lintel::RunEval(options, *config);
  if (options.command == "tune") return lintel::RunTune(options, *config);
  if (options.command == "train") return lintel::RunTrain(options, *config);
  if (options.command == "sheet") return lintel::RunSheet(options, *config);
  if (options.command == "check") return lintel::RunCheck(options, *config);
  if (options.command == "calibrate") return lintel::RunCalibrate(options, *config);
  if (options.command == "verify") return lintel::RunVerify(options, *config);
  if (options.command == "loop") return lintel::RunLoop(options, *config);
  return lintel::RunDetect(options, *config);
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  const auto options = lintel::ParseCli(argc, argv, &error);
  if (!options) {
    std::cerr << "lintel: " << error << "\n";
    return lintel::kExitUsage;
  }
  if (options->help) {
    std::cout << options->help_text;
    return CheckedStdout(lintel::kExitOk);
  }
  if (options->param_docs) {
    std::cout << lintel::ParamDocs();
    return CheckedStdout(lintel::kExitOk);
  }
  if (options->scene_docs) {
    std::cout << lintel::sim::SceneDocs();
    return CheckedStdout(lintel::kExitOk);
  }
  if (options->list_scenes) {
    for (const std::string& name : lintel::sim::BuiltinSceneNames())
      std::cout << name << "\t" << lintel::sim::BuiltinScene(name)->description << "\n";
    return CheckedStdout(lintel::kExitOk);
  }
  if (!options->dump_scene.empty()) {
    const lintel::sim::SceneLoad load = lintel::sim::ResolveScene(options->dump_scene);
    if (!load.scene) {
      for (const std::string& e : load.errors) std::cerr << "lintel: " << e << "\n";
      return lintel::kExitUsage;
    }
    std::cout << lintel::sim::SceneToJson(*load.scene);
    return CheckedStdout(lintel::kExitOk);
  }
  if (options->version) {
    std::cout << "lintel " << LINTEL_VERSION << "\n";
    return CheckedStdout(lintel::kExitOk);
  }
  if (!options->no_gui) {
    std::vector<std::string> errors;
    const auto config = lintel::ResolveConfig(*options, &errors);
    if (!config) {
      for (const std::string& e : errors) std::cerr << "lintel: " << e << "\n";
      return lintel::kExitUsage;
    }
    return lintel::RunGui(argc, argv, *options, &*config);
  }
  int code;
  try {
    code = Headless(*options);
  } catch (const std::exception& e) {  // broken invariants end here, with a message
    std::cerr << "lintel: internal error: " << e.what() << "\n";
    return 70;
  }
  return CheckedStdout(code);
}
