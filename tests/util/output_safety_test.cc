// Writes that never destroy and reads that never run away: the atomic writer and the streamed
// output file against devices, symlinks, "-", directories and a full filesystem (a 64 KiB tmpfs
// this test mounts; root only, else SKIPPED); strict JSON (overflow, duplicate keys, bounded
// reads); image headers that lie about their size.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "core/config/config.h"
#include "core/sources/image_file.h"
#include "core/util/atomic_file.h"
#include "core/util/json_read.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("out");
    dir_ = tmp_->path();
  }
  void TearDown() override {
    if (mounted_) ::umount2(full_.c_str(), MNT_DETACH);
    tmp_.reset();
  }
  // A 64 KiB tmpfs holding `old` as old.txt, then filled to the last byte. False: not root.
  bool FullFilesystem(const std::string& old) {
    full_ = dir_ / "full";
    fs::create_directories(full_);
    if (::mount("tmpfs", full_.c_str(), "tmpfs", 0, "size=64k") != 0) return false;
    mounted_ = true;
    std::ofstream(full_ / "old.txt", std::ios::binary) << old;
    std::ofstream fill(full_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (fill.write(block.data(), std::streamsize(block.size())) && fill.flush()) {
    }
    return true;
  }
  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_, full_;
  bool mounted_ = false;
};

TEST_F(OutputSafety, ACharacterDeviceStaysADevice) {
  const fs::path node = dir_ / "null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "SKIPPED: mknod needs root";
  std::string error;
  EXPECT_TRUE(WriteFileAtomically(node.string(), "{}\n", &error)) << error;
  OutputFile out;
  ASSERT_TRUE(out.Open(node.string(), &error)) << error;
  out.Write("a line\n");
  EXPECT_TRUE(out.Commit(&error)) << error;
  struct stat st {};
  ASSERT_EQ(::lstat(node.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device was replaced by a regular file";
  EXPECT_FALSE(fs::exists(dir_ / "null.partial"));
}

TEST_F(OutputSafety, ASymlinkKeepsPointingAtItsFileWhichIsReplaced) {
  std::ofstream(dir_ / "real.json") << "old";
  fs::create_symlink("real.json", dir_ / "link.json");
  std::string error;
  ASSERT_TRUE(WriteFileAtomically((dir_ / "link.json").string(), "new", &error)) << error;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_EQ(Slurp(dir_ / "real.json"), "new");
  OutputFile out;
  ASSERT_TRUE(out.Open((dir_ / "link.json").string(), &error)) << error;
  out.Write("streamed");
  ASSERT_TRUE(out.Commit(&error)) << error;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_EQ(Slurp(dir_ / "real.json"), "streamed");
}

TEST_F(OutputSafety, ADirectoryIsRefusedAndDashIsStandardOutput) {
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(dir_.string(), "x", &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  const auto target = ResolveOutputTarget("-", &error);
  ASSERT_TRUE(target);
  EXPECT_EQ(target->kind, OutputTarget::Kind::kStdout);
  const auto fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(ResolveOutputTarget(fifo.string(), &error)->kind, OutputTarget::Kind::kThrough);
}

TEST_F(OutputSafety, AnAbandonedStreamLeavesTheOldFileAndKeepsItsLines) {
  std::ofstream(dir_ / "out.jsonl") << "good\n";
  std::string error;
  OutputFile out;
  ASSERT_TRUE(out.Open((dir_ / "out.jsonl").string(), &error));
  out.Write("half a run\n");
  const std::string kept = out.Abandon();
  EXPECT_EQ(kept, test::PartialOf(dir_ / "out.jsonl"));
  EXPECT_EQ(Slurp(dir_ / "out.jsonl"), "good\n");
  EXPECT_EQ(Slurp(kept), "half a run\n");
}

TEST_F(OutputSafety, AFullFilesystemFailsTheWriteAndKeepsTheOldFile) {
  const std::string old = "{\"old\": true}\n";
  if (!FullFilesystem(old)) GTEST_SKIP() << "SKIPPED: mounting a tmpfs needs root";
  const std::string target = (full_ / "old.txt").string();
  const std::string big(200000, 'y');
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(target, big, &error));
  EXPECT_NE(error.find("No space left"), std::string::npos) << error;
  EXPECT_EQ(Slurp(target), old);

  OutputFile out;
  ASSERT_TRUE(out.Open(target, &error)) << error;
  for (int i = 0; i < 100; ++i) out.Write(big.substr(0, 3000) + "\n");
  EXPECT_FALSE(out.ok());
  EXPECT_FALSE(out.Commit(&error));
  EXPECT_NE(error.find(".partial: write failed"), std::string::npos) << error;
  EXPECT_NE(error.find("old.txt."), std::string::npos) << error;
  EXPECT_NE(error.find("left as it was"), std::string::npos) << error;
  EXPECT_EQ(Slurp(target), old);

  // The config writer is the same writer: a failed save keeps the old config byte for byte.
  Config config;
  EXPECT_FALSE(SaveConfigFile(target, config, &error));
  EXPECT_EQ(Slurp(target), old);
  size_t temporaries = 0;
  for (const auto& e : fs::directory_iterator(full_))
    temporaries += e.path().filename().string().rfind(".old.txt.tmp", 0) == 0;
  EXPECT_EQ(temporaries, 0u);
}

TEST(StrictJson, NestingDeeperThanTheLimitIsRefusedBeforeATreeIsBuilt) {
  std::string error;
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(ParseJsonStrict(ok, &error)) << error;
  const std::string deep = "{\"a\": " + ok + "}";
  EXPECT_FALSE(ParseJsonStrict(deep, &error));
  EXPECT_NE(error.find("nested deeper than 64 levels"), std::string::npos) << error;
  const std::string huge = std::string(300000, '[') + std::string(300000, ']');
  EXPECT_FALSE(ParseJsonStrict(huge, &error));
}

TEST(StrictJson, ReadingErrorsAreSaidInWordsNotLibraryCodes) {
  auto reading = [](const char* text, const char* key) {
    try {
      (void)nlohmann::json::parse(text).at(key).get<double>();
    } catch (const std::exception& e) {
      return ReadingError(e);
    }
    return std::string();
  };
  EXPECT_EQ(reading(R"({"row": "x"})", "row"), "expected a number, got a string");
  EXPECT_EQ(reading(R"({"rows": 1})", "row"), "missing \"row\"");
}

TEST(StrictJson, OverflowDuplicatesAndPositionsAreErrorsNotExceptions) {
  std::string error;
  EXPECT_FALSE(ParseJsonStrict(R"({"a": 1e309})", &error));
  EXPECT_NE(error.find("number overflow"), std::string::npos) << error;
  EXPECT_FALSE(ParseJsonStrict("{\"a\": 1,\n \"b\": {\"c\": 2, \"c\": 3}}", &error));
  EXPECT_NE(error.find("\"c\" is given twice"), std::string::npos) << error;
  EXPECT_TRUE(ParseJsonStrict(R"({"c": 1, "d": {"c": 2}})", &error))
      << "the same key in two objects is fine";
  EXPECT_FALSE(ParseJsonStrict("{\n  \"a\": ,\n}", &error));
  EXPECT_NE(error.find("line 2, column"), std::string::npos) << error;
  // Through the config reader: a clear refusal with the file's name, not an internal error.
  const ConfigLoad load = ParseConfig(
      R"({"lintel_config_version": 1, "params": {"vertical": {"edge_threshold": 1e309}}})",
      "big.json", Config{});
  EXPECT_FALSE(load.config);
  ASSERT_FALSE(load.errors.empty());
  EXPECT_NE(load.errors[0].find("big.json: not valid JSON: number overflow"), std::string::npos)
      << load.errors[0];
}

TEST(StrictJson, ReadsAreBounded) {
  std::string text, error;
  EXPECT_FALSE(ReadFileBounded("/dev/zero", 1 << 20, &text, &error));
  EXPECT_NE(error.find("larger than 1 MiB"), std::string::npos) << error;
  EXPECT_LE(text.size(), (1u << 20) + 65536);
  const ConfigLoad load = LoadConfigFile("/dev/zero", Config{});
  EXPECT_FALSE(load.config);
  EXPECT_FALSE(ReadFileBounded("/", 100, &text, &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
}

TEST_F(OutputSafety, AnImageHeaderClaimingTooManyPixelsIsRefusedBeforeDecoding) {
  // A real 8x6 PNG whose IHDR is rewritten to say 60000x60000 (the CRC no longer matches;
  // the size check comes first).
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(6, 8, CV_8UC3, cv::Scalar(1, 2, 3)), png);
  const fs::path ok = dir_ / "ok.png", liar = dir_ / "liar.png";
  std::ofstream(ok, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  EXPECT_EQ(ImageHeaderSize(ok.string()), cv::Size(8, 6));
  for (int i : {16, 20}) {
    png[size_t(i)] = 0;
    png[size_t(i) + 1] = 0;
    png[size_t(i) + 2] = 0xEA;
    png[size_t(i) + 3] = 0x60;
  }
  std::ofstream(liar, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  EXPECT_EQ(ImageHeaderSize(liar.string()), cv::Size(60000, 60000));
  std::string error;
  EXPECT_TRUE(ReadImageFile(liar.string(), &error).empty());
  EXPECT_NE(error.find("60000x60000"), std::string::npos) << error;
  EXPECT_NE(error.find("limit"), std::string::npos) << error;
  EXPECT_EQ(ReadImageFile(ok.string(), &error).size(), cv::Size(8, 6));
  // A JPEG's size from its start-of-frame segment.
  std::vector<uchar> jpg;
  cv::imencode(".jpg", cv::Mat(30, 40, CV_8UC3, cv::Scalar(9, 9, 9)), jpg);
  const fs::path j = dir_ / "a.jpg";
  std::ofstream(j, std::ios::binary)
      .write(reinterpret_cast<const char*>(jpg.data()), std::streamsize(jpg.size()));
  EXPECT_EQ(ImageHeaderSize(j.string()), cv::Size(40, 30));
}

}  // namespace
}  // namespace lintel
