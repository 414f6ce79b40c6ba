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
