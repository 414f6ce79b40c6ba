// Running the real `lintel` binary from a test, its output captured through files (no pipes
// to fill up, no shell).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace lintel::test {

struct Outcome {
  int exit_code = -1;  // -1 when killed by a signal
  std::string out;
  std::string err;
};

// Starts `binary args...` with stdout and stderr to `dir`/stdout.txt and stderr.txt.
pid_t StartBinary(const std::string& binary, const std::vector<std::string>& args,
                  const std::filesystem::path& dir);
int WaitExit(pid_t pid);  // the exit code, -1 when killed by a signal

// Runs lintel (LINTEL_BINARY_PATH) with `args` to the end.
Outcome RunLintel(const std::vector<std::string>& args, const std::filesystem::path& dir);
pid_t StartLintel(const std::vector<std::string>& args, const std::filesystem::path& dir);

}  // namespace lintel::test
