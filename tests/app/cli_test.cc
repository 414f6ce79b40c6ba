// The command line: a plain file argument opens the bench on it, as a viewer would; headless
// commands keep refusing what they do not know.
#include "app/cli.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lintel {
namespace {

std::optional<CliOptions> Parse(std::vector<std::string> args, std::string* error) {
  args.insert(args.begin(), "lintel");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return ParseCli(int(argv.size()), argv.data(), error);
}

TEST(Cli, APlainFileIsTheBenchsSource) {
  std::string error;
  auto o = Parse({"walk.mp4", "--frame", "12"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->source, "walk.mp4");
  EXPECT_TRUE(o->source_given);
  EXPECT_FALSE(o->no_gui);
  o = Parse({"--label-mode", "sim:glossy_corridor"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->source, "sim:glossy_corridor");
  EXPECT_TRUE(o->label_mode);
}

TEST(Cli, HeadlessAndASecondSourceStillRefuseAStrayArgument) {
  std::string error;
  EXPECT_FALSE(Parse({"--no-gui", "walk.mp4"}, &error));
  EXPECT_NE(error.find("unknown argument 'walk.mp4'"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--source", "a.mp4", "b.mp4"}, &error));
  EXPECT_NE(error.find("'b.mp4'"), std::string::npos) << error;
}

}  // namespace
}  // namespace lintel

namespace lintel {
namespace {

TEST(Cli, CalibrateCaptureNeedsItsDistanceAndFileAndRefusesBadNumbers) {
  std::string error;
  auto o = Parse({"--no-gui", "calibrate", "--capture", "--distance", "1.20", "--append", "s.json", "--pairs", "3",
                  "--columns", "200-420"},
                 &error);
  ASSERT_TRUE(o) << error;
  EXPECT_TRUE(o->capture);
  EXPECT_DOUBLE_EQ(o->distance_m, 1.2);
  EXPECT_EQ(o->append_file, "s.json");
  EXPECT_EQ(o->capture_pairs, 3);
  EXPECT_EQ(o->columns_first, 200);
  EXPECT_EQ(o->columns_last, 420);
  EXPECT_FALSE(Parse({"--no-gui", "calibrate", "--capture", "--append", "s.json"}, &error));
  EXPECT_NE(error.find("--distance M"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--no-gui", "calibrate", "--capture", "--distance", "120", "--append", "s.json"}, &error));
  EXPECT_NE(error.find("0.3 to 10"), std::string::npos) << error;  // typed in cm
  EXPECT_FALSE(Parse({"--no-gui", "calibrate", "--capture", "--distance", "1", "--append", "s", "--columns", "300-310"},
                     &error));
  EXPECT_NE(error.find("at least 20 wide"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--geometry", "800"}, &error));
  EXPECT_FALSE(Parse({"--layout", "sideways"}, &error));
  o = Parse({"--geometry", "1024x700", "--layout", "metrics"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->window_width, 1024);
  EXPECT_EQ(o->layout, "metrics");
}

}  // namespace
}  // namespace lintel
