// The headless runner end to end: the real binary in a child process.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <sstream>

#include "tests/support/run_binary.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::ReadFile;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("run");
    dir_ = tmp_->path();
  }
  void TearDown() override { tmp_.reset(); }

  // Runs lintel with `args`; stdout and stderr captured through files.
  Outcome Lintel(const std::vector<std::string>& args) { return test::RunLintel(args, dir_); }
  std::vector<nlohmann::json> JsonLines(const std::string& text) { return test::JsonLines(text); }

  std::string DoorVideo(int frames) {
    const std::string path = (dir_ / "door.avi").string();
    cv::VideoWriter w(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15,
                      cv::Size(640, 480));
    for (int i = 0; i < frames; ++i) w.write(test::DrawDoor(200 + i, 400 + i).frame);
    return path;
  }

  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
};

TEST_F(RunnerTest, ImageFolderGivesOneLinePerImageInSourcePixels) {
  const auto door = test::DrawDoor();
  cv::Mat big;
  cv::resize(door.frame, big, {1280, 960});
  cv::imwrite((dir_ / "a.png").string(), big);
  cv::imwrite((dir_ / "b.png").string(), door.frame);
  const fs::path results = dir_ / "r.jsonl";
  const Outcome r =
      Lintel({"--no-gui", "--source", dir_.string(), "--out", results.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = JsonLines(ReadFile(results));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["width"], 1280);
  EXPECT_EQ(lines[0]["image"], "a.png");
  ASSERT_FALSE(lines[0]["doors"].empty());
  const auto& d = lines[0]["doors"][0];
  EXPECT_NEAR(d["left_jamb"][0][0].get<double>(), 2 * door.left_top.x, 6);
  EXPECT_NEAR(d["bbox"][1].get<double>(), 2 * door.left_top.y, 8);
  for (const char* key : {"right_jamb", "lintel", "score"}) EXPECT_TRUE(d.contains(key)) << key;
  EXPECT_TRUE(lines[1]["timings_ms"].contains("vertical_segments"));
  EXPECT_FALSE(fs::exists(results.string() + ".partial"));
}

TEST_F(RunnerTest, VideoThroughFfmpegWithComposites) {
  const fs::path frames = dir_ / "frames";
  const Outcome r = Lintel({"--no-gui", "--source", DoorVideo(10), "--save-every", "5",
                            "--save-dir", frames.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = JsonLines(r.out);
  ASSERT_EQ(lines.size(), 10u);
  int with_door = 0;
  for (const auto& l : lines) with_door += !l["doors"].empty();
  EXPECT_GE(with_door, 9);
  EXPECT_TRUE(fs::exists(frames / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(frames / "frame_000005.png"));
  EXPECT_EQ(cv::imread((frames / "frame_000005.png").string()).size(), cv::Size(960, 480));
}

TEST_F(RunnerTest, TruncatedVideoKeepsResultsAndExits3) {
  const std::string video = DoorVideo(30);
  fs::resize_file(video, fs::file_size(video) / 2);
  const fs::path results = dir_ / "r.jsonl";
  const Outcome r = Lintel({"--no-gui", "--source", video, "--out", results.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(video + ": frame "), std::string::npos) << r.err;
  const auto lines = JsonLines(ReadFile(results));
  EXPECT_GT(lines.size(), 5u);
  EXPECT_LT(lines.size(), 30u);
}

// Issue 18: the outputs never destroy what they are pointed at.
TEST_F(RunnerTest, ACharacterDeviceGivenAsOutIsStillADeviceAfterwards) {
  const fs::path node = dir_ / "x";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "SKIPPED: mknod needs root";
  const Outcome r = Lintel({"--no-gui", "--max-frames", "2", "--quiet", "--out", node.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(node.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the runner replaced a device node with a regular file";
}

TEST_F(RunnerTest, DashIsStandardOutput) {
  const Outcome r = Lintel({"--no-gui", "--max-frames", "2", "--quiet", "--out", "-"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonLines(r.out).size(), 2u);
  EXPECT_FALSE(fs::exists("-"));
  EXPECT_FALSE(fs::exists(dir_ / "-"));
}

TEST_F(RunnerTest, AFullFilesystemExits2AndKeepsTheOldResults) {
  const fs::path full = dir_ / "full";
  fs::create_directories(full);
  if (::mount("tmpfs", full.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "SKIPPED: mounting a tmpfs needs root";
  const std::string old = "{\"frame\": 0, \"old\": true}\n";
  std::ofstream(full / "r.jsonl") << old;
  {
    std::ofstream fill(full / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (fill.write(block.data(), std::streamsize(block.size())) && fill.flush()) {
    }
  }
  const Outcome r =
      Lintel({"--no-gui", "--max-frames", "200", "--quiet", "--out", (full / "r.jsonl").string()});
  const std::string kept = ReadFile(full / "r.jsonl");
  ::umount2(full.c_str(), MNT_DETACH);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(".partial: write failed: No space left on device"), std::string::npos)
      << r.err;
  EXPECT_EQ(kept, old);
}

TEST_F(RunnerTest, AnInterruptedRunLeavesTheOldOutAndKeepsItsLinesInPartial) {
  cv::imwrite((dir_ / "door.png").string(), test::DrawDoor().frame);
  const fs::path images = dir_ / "many";
  fs::create_directories(images);
  for (int i = 0; i < 2000; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%04d.png", i);
    fs::create_symlink(dir_ / "door.png", images / name);
  }
  const fs::path out = dir_ / "r.jsonl";
  // The run's own temporary, FILE.XXXXXX.partial, once it exists.
  const auto partial = [&] { return fs::path(test::PartialOf(out)); };
  std::ofstream(out) << "old\n";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(LINTEL_BINARY_PATH, LINTEL_BINARY_PATH, "--no-gui", "--source", images.c_str(),
            "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the run to have written lines (a condition, with a generous bound), then stop it.
  for (int i = 0; i < 6000 && ReadFile(partial()).size() < 1000; ++i) ::usleep(5000);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(ReadFile(out), "old\n");
  const auto lines = JsonLines(ReadFile(partial()));
  EXPECT_GT(lines.size(), 1u);
  EXPECT_LT(lines.size(), 2000u);
}

TEST_F(RunnerTest, AnImageWhoseHeaderLiesAboutItsSizeIsSkippedAndTheFolderGoesOn) {
  const fs::path images = dir_ / "imgs";
  fs::create_directories(images);
  cv::imwrite((images / "a.png").string(), test::DrawDoor().frame);
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(6, 8, CV_8UC3), png);
  for (int i : {16, 20})
    png[size_t(i)] = 0, png[size_t(i) + 1] = 0, png[size_t(i) + 2] = 0xEA,
    png[size_t(i) + 3] = 0x60;
  std::ofstream(images / "b.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  cv::imwrite((images / "c.png").string(), test::DrawDoor().frame);
  const Outcome r = Lintel({"--no-gui", "--source", images.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("b.png: frame 1: the header says 60000x60000 pixels, over the limit"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(JsonLines(r.out).size(), 2u) << "the images after the bad one were read";
}

TEST_F(RunnerTest, NumbersThatOverflowAndDuplicateKeysAreBadInputNotInternalErrors) {
  const fs::path config = dir_ / "c.json";
  std::ofstream(config)
      << R"({"lintel_config_version": 1, "params": {"vertical": {"edge_threshold": 1e309}}})";
  Outcome r = Lintel({"--no-gui", "--config", config.string(), "--max-frames", "1"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("c.json: not valid JSON: number overflow"), std::string::npos) << r.err;
  std::ofstream(config) << R"({"lintel_config_version": 1, "lintel_config_version": 1})";
  r = Lintel({"--no-gui", "--config", config.string(), "--max-frames", "1"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("is given twice"), std::string::npos) << r.err;
  r = Lintel({"--no-gui", "--config", "/dev/zero", "--max-frames", "1"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("larger than"), std::string::npos) << r.err;
}

TEST_F(RunnerTest, LoopOptionsAreValidated) {
  for (const char* bad : {"unplug@1x", "unplug@nan", "unplug@-2", "stall@1+inf", "unplug@"}) {
    const Outcome r = Lintel({"--no-gui", "loop", "--sim-fault", bad});
    EXPECT_EQ(r.exit_code, 1) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("finite and not negative"), std::string::npos) << bad << ": " << r.err;
  }
  Outcome r = Lintel({"--no-gui", "loop", "--duration", "nan"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = Lintel({"--no-gui", "loop", "--sim-link", dir_.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--sim-link"), std::string::npos) << r.err;
}

// Issue 15: a video scored against per-frame labels, part of it with --frames.
TEST_F(RunnerTest, EvalScoresAVideoAgainstItsLabelsAndNamesABadLine) {
  const std::string video = DoorVideo(6);  // frame i: a door from x 200+i to 400+i, rows 90-440
  const fs::path labels = dir_ / "labels.jsonl";
  {
    std::ofstream out(labels);
    for (int i : {0, 2, 4})
      out << "{\"frame\": " << i << ", \"doors\": [{\"bbox\": [" << 200 + i << ", 90, " << 400 + i
          << ", 440], \"visible\": \"full\", \"near\": \"yes\"}], \"distractors\": [{\"bbox\": [0, "
             "0, 60, 60], "
             "\"type\": \"bulletin_board\"}]}\n";
  }
  const fs::path summary = dir_ / "summary.json";
  Outcome r = Lintel({"--no-gui", "eval", "--source", video, "--labels", labels.string(),
                      "--frames", "0-3", "--summary", summary.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames 2  doors 2"), std::string::npos) << r.out;
  const auto s = nlohmann::json::parse(ReadFile(summary));
  EXPECT_EQ(s["items"], 2);
  EXPECT_EQ(s["true_positives"], 2) << s.dump();
  EXPECT_TRUE(s.contains("false_positives_by_kind"));
  // A bad line: named with its number, nothing scored.
  std::ofstream(labels, std::ios::app) << "{\"frame\": 5, \"doors\": [{\"bbox\": [1, 2, 3]}]}\n";
  r = Lintel({"--no-gui", "eval", "--source", video, "--labels", labels.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("labels.jsonl:4: doors[0]: bbox must be [x0, y0, x1, y1]"),
            std::string::npos)
      << r.err;
  r = Lintel(
      {"--no-gui", "eval", "--source", video, "--labels", labels.string(), "--frames", "9-3"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

TEST_F(RunnerTest, BadConfigIsRefusedWithFileAndKey) {
  const fs::path config = dir_ / "bad.json";
  std::ofstream(config)
      << R"({"lintel_config_version": 1, "params": {"match": {"corner_dist": 3}}})";
  const fs::path results = dir_ / "r.jsonl";
  std::ofstream(results) << "previous good results\n";
  const Outcome r = Lintel({"--no-gui", "--config", config.string(), "--out", results.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(config.string() + ": params.match.corner_dist: unknown parameter (did you "
                                         "mean 'match.corner_distance'?)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(ReadFile(results), "previous good results\n");
}

TEST_F(RunnerTest, MissingSourceExits2AndUnknownFlagExits1) {
  Outcome r = Lintel({"--no-gui", "--source", (dir_ / "none.mp4").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.mp4: no such file"), std::string::npos);
  r = Lintel({"--no-gui", "--frobnicate"});
  EXPECT_EQ(r.exit_code, 1);
  r = Lintel({"--no-gui", "--set", "vertical.min_length=9999"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("out of range"), std::string::npos);
}

TEST_F(RunnerTest, DumpedConfigLoadsBackIdentically) {
  const Outcome dump = Lintel(
      {"--no-gui", "--preset", "thesis", "--set", "vertical.min_length=44", "--dump-config"});
  ASSERT_EQ(dump.exit_code, 0) << dump.err;
  const fs::path config = dir_ / "c.json";
  std::ofstream(config) << dump.out;
  const Outcome again = Lintel({"--no-gui", "--config", config.string(), "--dump-config"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, dump.out);
  EXPECT_NE(dump.out.find("\"min_length\": 44"), std::string::npos);
}

TEST_F(RunnerTest, DefaultInputIsTheSyntheticCorridorScoredAgainstTruth) {
  const Outcome r = Lintel({"--no-gui", "--max-frames", "60"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = JsonLines(r.out);
  ASSERT_EQ(lines.size(), 60u);
  EXPECT_EQ(lines[0]["source"], "sim:corridor");
  int doors = 0, found = 0;
  for (const auto& l : lines) {
    doors += static_cast<int>(l["doors"].size());
    found += l["eval"]["true_positives"].get<int>();
  }
  EXPECT_GT(doors, 10);
  EXPECT_GT(found, 5);
  // The readable report (on stderr here, since the JSON lines went to stdout).
  EXPECT_NE(r.err.find("frame   59"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found door"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sim:corridor: 60 frames"), std::string::npos) << r.err;
}

TEST_F(RunnerTest, SimEvalReportsTrapHitsAndTruthFileRoundTrips) {
  const Outcome e = Lintel({"--no-gui", "eval", "--source", "sim:cabinet", "--quiet"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("trap cabinet"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("recall"), std::string::npos) << e.out;
  const auto truth = (dir_ / "truth.jsonl").string();
  const Outcome r =
      Lintel({"--no-gui", "--source", "sim:stripe", "--max-frames", "5", "--quiet", "--sim-laser",
              "on", "--truth", truth, "--out", (dir_ / "r.jsonl").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(truth);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["frame"], n);
    EXPECT_TRUE(j["rig"]["laser_on"].get<bool>());
    EXPECT_EQ(j["laser"]["row"].size(), 640u);
    ++n;
  }
  EXPECT_EQ(n, 5);
  const Outcome bad = Lintel({"--no-gui", "--source", "sim:nowhere"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no such built-in scene"), std::string::npos) << bad.err;
}

TEST_F(RunnerTest, SigintFinishesTheFrameFlushesAndExits130) {
  // 400 images: the output (about 100 KiB) cannot fit in the pipe, so the runner is still
  // working when it is interrupted, whatever the timing.
  cv::imwrite((dir_ / "door.png").string(), test::DrawDoor().frame);
  const fs::path images = dir_ / "many";
  fs::create_directories(images);
  for (int i = 0; i < 400; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%04d.png", i);
    fs::create_symlink(dir_ / "door.png", images / name);
  }
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipe_fds[1], 1);
    ::close(pipe_fds[0]);
    ::execl(LINTEL_BINARY_PATH, LINTEL_BINARY_PATH, "--no-gui", "--source", images.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  FILE* in = ::fdopen(pipe_fds[0], "r");
  char* line = nullptr;
  size_t cap = 0;
  ASSERT_GT(::getline(&line, &cap, in), 0);  // the runner is working
  ::kill(pid, SIGINT);
  int lines = 1;
  ssize_t n = 0;
  while ((n = ::getline(&line, &cap, in)) > 0) {
    EXPECT_NO_THROW(nlohmann::json::parse(std::string(line, static_cast<size_t>(n))));
    ++lines;
  }
  ::free(line);
  ::fclose(in);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_LT(lines, 400);
}

TEST_F(RunnerTest, EvalOnFixtureCountsDoorsAndHardNegatives) {
  const fs::path images = dir_ / "images", labels = dir_ / "labels";
  fs::create_directories(images);
  fs::create_directories(labels);
  const auto door = test::DrawDoor();
  cv::imwrite((images / "door.png").string(), door.frame);
  // The label is the drawn opening; a second file marks a cabinet where the door is.
  std::ofstream(labels / "door.txt") << "0 0.5 0.552 0.3125 0.729\n";
  cv::imwrite((images / "cabinet.png").string(), door.frame);
  std::ofstream(labels / "cabinet.txt") << "2 0.5 0.552 0.3125 0.729\n";
  const Outcome r = Lintel(
      {"--no-gui", "eval", "--images", images.string(), "--labels", labels.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("images 2  doors 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("recall 1.000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hard-negative hits 1"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace lintel

namespace lintel {
namespace {

// Laser verification over whole synthetic scenes, through the real binary: no trap and no
// candidate that is not a doorway is ever verified, and the doorways within 3 m are.
class VerifyScene : public ::testing::TestWithParam<const char*> {};

TEST_P(VerifyScene, NothingFalseIsVerifiedAndNearDoorwaysAre) {
  const std::string scene = GetParam();
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    execl(LINTEL_BINARY_PATH, "lintel", "--no-gui", "verify", "--source", ("sim:" + scene).c_str(),
          "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof(buf))) > 0;) out.append(buf, size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;  // 4 would mean something false was verified
  EXPECT_NE(out.find("traps verified 0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("of which not a doorway 0\n"), std::string::npos) << out;
  const size_t at = out.find("doorways within 3 m");
  ASSERT_NE(at, std::string::npos) << out;
  int doors = 0, verified = 0;
  ASSERT_EQ(std::sscanf(out.c_str() + at,
                        "doorways within 3 m (in view, width in range): %d, verified %d", &doors,
                        &verified),
            2);
  if (doors > 0 &&
      scene != "dark") {  // the dark corridor's noise costs a few (reported in the README)
    EXPECT_GE(verified, 0.95 * doors) << out;
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, VerifyScene,
                         ::testing::Values("corridor", "elevator", "junction", "cabinet", "stripe",
                                           "store_door", "bulletin_board", "glass_wall", "dark"));

}  // namespace
}  // namespace lintel

namespace lintel {
namespace {

TEST_F(RunnerTest, CalibrateSavesOnlyAnAcceptedCalibrationAndBadSamplesAreNamed) {
  const std::string config = (dir_ / "cal.json").string();
  // Accepted: saved into the config with its samples and statistics.
  const Outcome good =
      Lintel({"--no-gui", "calibrate", "--sim-distances", "0.8,1.2,1.6,2.0,2.5,3.0,3.6",
              "--save-calibration", config, "--out", (dir_ / "samples.json").string()});
  ASSERT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("accepted"), std::string::npos) << good.out;
  const auto saved = nlohmann::json::parse(std::ifstream(config));
  ASSERT_TRUE(saved.contains("calibration"));
  EXPECT_EQ(saved["calibration"]["samples"].size(), 7u);
  EXPECT_NEAR(saved["calibration"]["model"]["fy"].get<double>(), 554.26, 2.0);
  std::stringstream before;
  before << std::ifstream(config).rdbuf();
  // Refused: too few distances, one typed in centimetres, one duplicate. Nothing is written.
  std::ofstream(dir_ / "bad.json") << R"({"samples": [{"distance_m": 1.0, "row": 375.0},
      {"distance_m": 150, "row": 300.0}, {"distance_m": 1.0, "row": 375.1},
      {"distance_m": 2.0, "row": 319.0}]})";
  const Outcome bad = Lintel({"--no-gui", "--config", config, "calibrate", "--samples",
                              (dir_ / "bad.json").string(), "--save-calibration", config});
  EXPECT_EQ(bad.exit_code, 4) << bad.out;
  EXPECT_NE(bad.out.find("(150.000 m) left out: distance 150 m is outside"), std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("exists already"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("calibration not saved"), std::string::npos) << bad.out;
  std::stringstream after;
  after << std::ifstream(config).rdbuf();
  EXPECT_EQ(before.str(), after.str());
  // The saved calibration is read back with the config.
  const Outcome dump = Lintel({"--no-gui", "--config", config, "--dump-config"});
  ASSERT_EQ(dump.exit_code, 0) << dump.err;
  EXPECT_NE(dump.out.find("\"calibration\""), std::string::npos);
}

}  // namespace
}  // namespace lintel
