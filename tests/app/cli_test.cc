// The command line: a plain file argument opens the bench on it, as a viewer would; headless
// commands keep refusing what they do not know.
#include "app/cli/cli.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lintel {
namespace {

// A parse against the program's table of commands (the bench's run is not called here).
struct Parsed {
  CommandTable table;
  ParsedCli cli;
  template <typename Args>
  const Args& As() const {
    return dynamic_cast<const CommandOf<Args>&>(*cli.command).args();
  }
  std::string Name() const { return cli.command->Name(); }
};

std::optional<Parsed> Parse(std::vector<std::string> args, std::string* error) {
  args.insert(args.begin(), "lintel");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  Parsed p;
  p.table = MakeCommands([](const GuiArgs&, const Config&) { return 0; });
  auto cli = ParseCli(int(argv.size()), argv.data(), p.table, error);
  if (!cli) return std::nullopt;
  p.cli = *cli;
  return p;
}

TEST(Cli, APlainFileIsTheBenchsSource) {
  std::string error;
  auto o = Parse({"walk.mp4", "--frame", "12"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->cli.global.source, "walk.mp4");
  EXPECT_TRUE(o->cli.global.source_given);
  EXPECT_FALSE(o->cli.global.no_gui);
  o = Parse({"--label-mode", "sim:glossy_corridor"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->cli.global.source, "sim:glossy_corridor");
  EXPECT_TRUE(o->As<GuiArgs>().label_mode);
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
  auto o = Parse({"--no-gui", "calibrate", "--capture", "--distance", "1.20", "--append", "s.json",
                  "--pairs", "3", "--columns", "200-420"},
                 &error);
  ASSERT_TRUE(o) << error;
  EXPECT_TRUE(o->As<CalibrateArgs>().capture);
  EXPECT_DOUBLE_EQ(o->As<CalibrateArgs>().distance_m, 1.2);
  EXPECT_EQ(o->As<CalibrateArgs>().append_file, "s.json");
  EXPECT_EQ(o->As<CalibrateArgs>().capture_pairs, 3);
  EXPECT_EQ(o->As<CalibrateArgs>().columns_first, 200);
  EXPECT_EQ(o->As<CalibrateArgs>().columns_last, 420);
  EXPECT_FALSE(Parse({"--no-gui", "calibrate", "--capture", "--append", "s.json"}, &error));
  EXPECT_NE(error.find("--distance M"), std::string::npos) << error;
  EXPECT_FALSE(Parse(
      {"--no-gui", "calibrate", "--capture", "--distance", "120", "--append", "s.json"}, &error));
  EXPECT_NE(error.find("0.3 to 10"), std::string::npos) << error;  // typed in cm
  EXPECT_FALSE(Parse({"--no-gui", "calibrate", "--capture", "--distance", "1", "--append", "s",
                      "--columns", "300-310"},
                     &error));
  EXPECT_NE(error.find("at least 20 wide"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--geometry", "800"}, &error));
  EXPECT_FALSE(Parse({"--layout", "sideways"}, &error));
  o = Parse({"--geometry", "1024x700", "--layout", "metrics"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->As<GuiArgs>().window_width, 1024);
  EXPECT_EQ(o->As<GuiArgs>().layout, "metrics");
}

}  // namespace
}  // namespace lintel

namespace lintel {
namespace {

// Options are scoped to the commands that read them (issue 16): a flag of another command is
// refused, and the message says whose it is.
TEST(Cli, AnOptionOfAnotherCommandIsRefusedAndItsOwnerNamed) {
  std::string error;
  EXPECT_FALSE(Parse({"--no-gui", "run", "--budget", "5"}, &error));
  EXPECT_NE(error.find("--budget is an option of tune, not of run"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--no-gui", "--budget", "5"}, &error));  // run is the default command
  EXPECT_NE(error.find("not of run"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--no-gui", "loop", "--labels", "x.jsonl"}, &error));
  EXPECT_NE(error.find("an option of gui, eval, tune"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--screenshot", "a.png", "--no-gui", "eval"}, &error));
  EXPECT_NE(error.find("--screenshot is an option of gui"), std::string::npos) << error;
  // The global options go before or after the command word.
  auto o =
      Parse({"--no-gui", "--config", "c.json", "tune", "--budget", "5", "--source", "sim:corridor"},
            &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->Name(), "tune");
  EXPECT_EQ(o->As<TuneArgs>().budget, 5);
  EXPECT_EQ(o->cli.global.config_file, "c.json");
  EXPECT_EQ(o->cli.global.source, "sim:corridor");
  // A value that is also a command word is a value.
  o = Parse({"--layout", "run", "sim:corridor"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_EQ(o->As<GuiArgs>().layout, "run");
  EXPECT_FALSE(o->cli.global.no_gui);
}

// Every number is read one way: whole, finite, in range, with the unit in the message.
TEST(Cli, NumbersAreWholeFiniteAndInRangeWithTheUnitSaid) {
  std::string error;
  EXPECT_FALSE(
      Parse({"--no-gui", "calibrate", "--capture", "--distance", "1.5m", "--append", "s"}, &error));
  EXPECT_NE(error.find("metres"), std::string::npos) << error;
  EXPECT_FALSE(
      Parse({"--no-gui", "calibrate", "--capture", "--distance", "nan", "--append", "s"}, &error));
  EXPECT_FALSE(Parse(
      {"--no-gui", "calibrate", "--capture", "--distance", "1", "--append", "s", "--pairs", "2.5"},
      &error));
  EXPECT_NE(error.find("--pairs: expected laser pairs from 1 to 50, got '2.5'"), std::string::npos)
      << error;
  EXPECT_FALSE(Parse({"--no-gui", "--sim-speed", "inf"}, &error));
  EXPECT_NE(error.find("m/s"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--no-gui", "loop", "--duration", "-1"}, &error));
  EXPECT_NE(error.find("seconds"), std::string::npos) << error;
  EXPECT_FALSE(Parse({"--no-gui", "eval", "--iou", "0"}, &error));
  EXPECT_NE(error.find("an IoU in (0, 1]"), std::string::npos) << error;
}

// The help is generated from the declarations: each command lists its own options only.
TEST(Cli, HelpIsGeneratedPerCommand) {
  std::string error;
  auto o = Parse({"--no-gui", "eval", "--help"}, &error);
  ASSERT_TRUE(o) << error;
  EXPECT_TRUE(o->cli.global.help);
  EXPECT_NE(o->cli.help_text.find("--labels"), std::string::npos) << o->cli.help_text;
  EXPECT_EQ(o->cli.help_text.find("--budget"), std::string::npos) << o->cli.help_text;
  o = Parse({"--help"}, &error);
  ASSERT_TRUE(o) << error;
  for (const char* word :
       {"loop", "eval", "tune", "calibrate", "--no-gui", "--config", "--verbose", "70"})
    EXPECT_NE(o->cli.help_text.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace lintel
