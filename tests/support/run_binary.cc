#include "tests/support/run_binary.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/temp_dir.h"

namespace lintel::test {

pid_t StartBinary(const std::string& binary, const std::vector<std::string>& args,
                  const std::filesystem::path& dir) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  std::vector<std::string> owned = args;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv = {const_cast<char*>(binary.c_str())};
    for (auto& a : owned) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int WaitExit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

pid_t StartLintel(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  return StartBinary(LINTEL_BINARY_PATH, args, dir);
}

Outcome RunLintel(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  const int code = WaitExit(StartLintel(args, dir));
  return {code, ReadFile(dir / "stdout.txt"), ReadFile(dir / "stderr.txt")};
}

}  // namespace lintel::test
