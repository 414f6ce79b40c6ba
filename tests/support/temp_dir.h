// A folder of its own for each test, removed when the test ends, and small file helpers.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lintel::test {

// fs::temp_directory_path()/lintel_PREFIX_PID_TESTNAME, created empty; removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string ReadFile(const std::filesystem::path& p);  // "" when absent
// The temporary an output writer keeps for `file` (FILE.XXXXXX.partial beside it); "" none.
std::string PartialOf(const std::filesystem::path& file);
// One JSON value per line; a line that is not JSON fails the test where it is read.
std::vector<nlohmann::json> JsonLines(const std::string& text);

}  // namespace lintel::test
