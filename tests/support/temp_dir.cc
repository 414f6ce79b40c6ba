#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace lintel::test {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  path_ = fs::temp_directory_path() / ("lintel_" + prefix + "_" + std::to_string(::getpid()) + "_" +
                                       (info ? info->name() : "suite"));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string PartialOf(const std::filesystem::path& file) {
  std::error_code ec;
  const std::string prefix = file.filename().string() + ".";
  for (const auto& e : std::filesystem::directory_iterator(file.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > prefix.size() + 8 && name.rfind(prefix, 0) == 0 &&
        name.substr(name.size() - 8) == ".partial")
      return e.path().string();
  }
  return "";
}

std::string ReadFile(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p, std::ios::binary).rdbuf();
  return s.str();
}

std::vector<nlohmann::json> JsonLines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << "not JSON: " << line;
    lines.push_back(j);
  }
  return lines;
}

}  // namespace lintel::test
