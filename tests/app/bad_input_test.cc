// Issue 29's data defects, each through the real binary: deep JSON, a calibration saved into a
// config that has more in it, writes that must not lose data (standard output included),
// temporaries that are the run's own, concurrent appends, file names that are not UTF-8,
// unbounded readers and options the video eval ignored.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/record/recording.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;
using test::Outcome;
using test::ReadFile;

class BadInput : public ::testing::Test {
 protected:
  BadInput()
      : dir_("bad_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())) {}
  Outcome Lintel(const std::vector<std::string>& args) {
    return test::RunLintel(args, dir_.path());
  }
  std::string P(const std::string& name) const { return dir_ / name; }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(P(name), std::ios::binary) << text;
  }
  test::TempDir dir_;
};

std::string Deep(int levels) {
  return std::string(size_t(levels), '[') + std::string(size_t(levels), ']');
}

// Item 4: 300,000 brackets crashed the program (a stack overflow copying the tree).
TEST_F(BadInput, DeepJsonIsRefusedWithAMessageEverywhereItIsRead) {
  Write("d.json", Deep(300000));
  Outcome r = Lintel({"--no-gui", "--config", P("d.json"), "--dump-config"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err;
  r = Lintel({"--no-gui", "--source", "sim:" + P("d.json"), "--max-frames", "1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err;
  // A recording whose header holds it: replay refuses it by name.
  {
    std::string error;
    auto w = loop::RecordingWriter::Open(P("deep.rec"), &error);
    ASSERT_TRUE(w) << error;
    w->Header({Deep(100000), 1.0, "sim:corridor"});
    ASSERT_TRUE(w->Close(&error)) << error;
  }
  r = Lintel({"--no-gui", "loop", "--replay", P("deep.rec")});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.exit_code, 139) << "no crash";
  EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err;
  // Bookmarks, labels and samples readers too.
  r = Lintel({"--no-gui", "check", "--bookmarks", P("d.json")});
  EXPECT_NE(r.err.find("nested deeper"), std::string::npos) << r.err;
  r = Lintel({"--no-gui", "calibrate", "--samples", P("d.json")});
  EXPECT_NE(r.err.find("nested deeper"), std::string::npos) << r.err;
}

// Item 5: README step 4 as written replaced the config with a fresh one.
TEST_F(BadInput, SaveCalibrationMergesIntoTheConfigAndKeepsTheRest) {
  const Outcome cap = Lintel({"--no-gui", "calibrate", "--sim-distances",
                              "0.8,1.2,1.6,2.0,2.5,3.0,3.6,4.2", "--out", P("good.json")});
  ASSERT_EQ(cap.exit_code, 0) << cap.err;
  Write("chair.json", R"({"lintel_config_version": 1, "preset": "default",
    "params": {"vertical": {"edge_threshold": 21}},
    "devices": {"controller": {"port": "/dev/ttyACM7", "baud": 115200},
                "glove": {"port": "/dev/ttyUSB3", "baud": 57600}},
    "glove_patterns": {"tap": {"repeats": 2, "frames": [{"ms": 150, "tactors": [0,0,0,0,255,0,0,0,0]}]}}})");
  const Outcome r = Lintel({"--no-gui", "calibrate", "--samples", P("good.json"),
                            "--save-calibration", P("chair.json")});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(ReadFile(P("chair.json")));
  EXPECT_TRUE(j.contains("calibration"));
  EXPECT_EQ(j["params"]["vertical"]["edge_threshold"], 21);
  EXPECT_EQ(j["devices"]["controller"]["port"], "/dev/ttyACM7");
  EXPECT_EQ(j["devices"]["glove"]["port"], "/dev/ttyUSB3");
  EXPECT_TRUE(j["glove_patterns"].contains("tap"));
  // A config that does not load is not replaced by a new one.
  Write("broken.json",
        R"({"lintel_config_version": 1, "params": {"vertical": {"edge_treshold": 3}}})");
  const std::string before = ReadFile(P("broken.json"));
  const Outcome b = Lintel({"--no-gui", "calibrate", "--samples", P("good.json"),
                            "--save-calibration", P("broken.json")});
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("cannot merge the calibration"), std::string::npos) << b.err;
  EXPECT_EQ(ReadFile(P("broken.json")), before);
}

// Item 6: eval --out, sheet, standard output.
TEST_F(BadInput, EveryOutputIsCheckedAndAFailedOneExits2) {
  Outcome r = Lintel({"--no-gui", "eval", "--source", "sim:corridor", "--max-frames", "3", "--out",
                      "/dev/full", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  r = Lintel({"--no-gui", "sheet", "--out", P("sheet.xyz")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no image format for the extension '.xyz'"), std::string::npos) << r.err;
  r = Lintel({"--no-gui", "sheet", "--out", "/dev/null"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Standard output on a full disk: said, exit 2 (through a shell, for the redirection).
  for (const std::string& cmd :
       {std::string(LINTEL_BINARY_PATH) + " --no-gui --dump-config > /dev/full 2>" + P("e.txt"),
        std::string(LINTEL_BINARY_PATH) + " --no-gui --dump-scene corridor > /dev/full 2>" +
            P("e.txt")}) {
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << cmd;
    EXPECT_NE(ReadFile(P("e.txt")).find("standard output: write failed"), std::string::npos);
  }
  // A reader that goes away is an interruption (130), as documented, not a failed write.
  const int head = std::system((std::string("bash -c 'set -o pipefail; ") + LINTEL_BINARY_PATH +
                                " --no-gui --max-frames 60 --quiet | head -1 >/dev/null'")
                                   .c_str());
  EXPECT_EQ(WEXITSTATUS(head), 130);
  // --save-dir that cannot be made: refused before any work, not silently empty.
  Write("plain", "a file where the folder should be");
  r = Lintel({"--no-gui", "eval", "--source", "sim:corridor", "--max-frames", "2", "--save-dir",
              P("plain") + "/frames", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--save-dir"), std::string::npos) << r.err;
  // An --out that cannot be written at the end of a long run is refused at its start.
  r = Lintel({"--no-gui", "loop", "--duration", "30", "--summary", P("no/such/folder/s.json")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nothing was run"), std::string::npos) << r.err;
}

// Item 7: a temporary of the run's own, created exclusively.
TEST_F(BadInput, ARunNeverFollowsAPlantedPartialAndTwoRunsNeverMix) {
  Write("victim.txt", "precious\n");
  fs::create_symlink(P("victim.txt"), P("x.jsonl.partial"));
  Outcome r = Lintel({"--no-gui", "--max-frames", "3", "--out", P("x.jsonl"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(P("victim.txt")), "precious\n");
  EXPECT_FALSE(fs::is_symlink(P("x.jsonl")));
  EXPECT_EQ(test::JsonLines(ReadFile(P("x.jsonl"))).size(), 3u);
  // Two runs on one --out at once: both finish, and the file is one run's, whole.
  fs::create_directories(dir_.path() / "a");
  fs::create_directories(dir_.path() / "b");
  const pid_t a = test::StartLintel(
      {"--no-gui", "--max-frames", "40", "--out", P("two.jsonl"), "--quiet", "--sim-seed", "1"},
      dir_.path() / "a");
  const pid_t b = test::StartLintel(
      {"--no-gui", "--max-frames", "40", "--out", P("two.jsonl"), "--quiet", "--sim-seed", "2"},
      dir_.path() / "b");
  EXPECT_EQ(test::WaitExit(a), 0);
  EXPECT_EQ(test::WaitExit(b), 0);
  const auto lines = test::JsonLines(ReadFile(P("two.jsonl")));
  ASSERT_EQ(lines.size(), 40u);
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i]["frame"], int(i));
}

// Item 9: a file name that is not UTF-8.
TEST_F(BadInput, AFileNameThatIsNotUtf8IsEscapedInJsonOrRefusedWhereItMustRoundTrip) {
  const std::string odd = P("\xff.png");
  cv::imwrite(odd, test::DrawDoor().frame);
  Outcome r = Lintel({"--no-gui", "--source", odd, "--out", P("o.jsonl"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = test::JsonLines(ReadFile(P("o.jsonl")));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0]["source"].get<std::string>().find("\\xff.png"), std::string::npos);
  r = Lintel({"--no-gui", "calibrate", "--capture", "--distance", "1.2", "--append",
              P("s\xff.json"), "--source", "sim:calibration"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not valid UTF-8"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(P("s\xff.json.frames"))) << "refused before any laser pair";
}

// Item 10: a label file that is /dev/zero, or a folder.
TEST_F(BadInput, UnboundedOrWrongLabelFilesAreNamedNotCountedEmpty) {
  fs::create_directories(P("images"));
  fs::create_directories(P("labels"));
  cv::imwrite(P("images/a.png"), test::DrawDoor().frame);
  cv::imwrite(P("images/b.png"), test::DrawDoor().frame);
  fs::create_symlink("/dev/zero", P("labels/a.txt"));
  fs::create_directories(P("labels/b.txt"));
  const Outcome r =
      Lintel({"--no-gui", "eval", "--images", P("images"), "--labels", P("labels"), "--quiet"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("a.txt: larger than 1 MiB; not read"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("b.txt: is a directory"), std::string::npos) << r.err;
}

// Item 11: eval on a video with labels honours --out, --save-dir, --save-every, --max-frames.
TEST_F(BadInput, VideoEvalHonoursItsOutputOptions) {
  {
    cv::VideoWriter w(P("walk.avi"), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                      15, cv::Size(640, 480));
    for (int i = 0; i < 12; ++i) w.write(test::DrawDoor(200 + i, 400 + i).frame);
  }
  std::string labels;
  for (int f = 0; f < 10; f += 2)
    labels += "{\"frame\": " + std::to_string(f) +
              ", \"doors\": [{\"bbox\": [200, 60, 400, 420], \"visible\": \"full\", \"near\": "
              "\"yes\"}]}\n";
  Write("walk.jsonl", labels);
  const Outcome r = Lintel({"--no-gui", "eval", "--source", P("walk.avi"), "--labels",
                            P("walk.jsonl"), "--max-frames", "3", "--out", P("v.jsonl"),
                            "--save-dir", P("frames"), "--save-every", "2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames 3"), std::string::npos) << r.out;
  const auto lines = test::JsonLines(ReadFile(P("v.jsonl")));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["frame"], 0);
  EXPECT_EQ(lines[2]["frame"], 4);
  EXPECT_TRUE(lines[0].contains("eval"));
  // Every second evaluated frame: frames 0 and 4.
  EXPECT_TRUE(fs::exists(P("frames/frame_000000.png")));
  EXPECT_FALSE(fs::exists(P("frames/frame_000002.png")));
  EXPECT_TRUE(fs::exists(P("frames/frame_000004.png")));
}

// Smaller items.
TEST_F(BadInput, SmallerItems) {
  // A bookmark at frame 4294967296 is not frame 0.
  Write("b.json", R"({"lintel_bookmarks_version": 1, "source": "sim:corridor",
    "bookmarks": [{"frame": 4294967296, "kind": "correct", "detections": []}]})");
  Outcome r = Lintel({"--no-gui", "check", "--bookmarks", P("b.json")});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("frame must be a whole number"), std::string::npos) << r.err;
  // --source '' and --out= are named, not taken for a file called "" or "--quiet".
  r = Lintel({"--no-gui", "--source", ""});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--source: expected a file name, got nothing"), std::string::npos) << r.err;
  r = Lintel({"--no-gui", "--out=", "--quiet"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir_.path() / "--quiet"));
}

}  // namespace
}  // namespace lintel
