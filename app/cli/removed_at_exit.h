// A folder removed when the command ends (the simulated devices' ptys and link): declared
// before what lives in it, so it is removed after that has closed.
#pragma once

#include <filesystem>
#include <string>

namespace lintel {

struct RemovedAtExit {
  std::string dir;
  RemovedAtExit() = default;
  RemovedAtExit(const RemovedAtExit&) = delete;
  RemovedAtExit& operator=(const RemovedAtExit&) = delete;
  ~RemovedAtExit() {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace lintel
