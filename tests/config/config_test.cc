// Config JSON: round trip, every error kind, atomic save.
#include "core/config/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/params/param_table.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

std::string Joined(const ConfigLoad& load) {
  std::string all;
  for (const auto& e : load.errors) all += e + "\n";
  return all;
}

TEST(Config, RoundTripKeepsEveryValue) {
  Config config;
  config.detector = MakePreset(Preset::kThesis);
  config.detector.vertical.min_length = 33;
  const ConfigLoad load = ParseConfig(ConfigToJson(config), "mem.json", Config{});
  ASSERT_TRUE(load.config) << Joined(load);
  for (const ParamSpec& spec : ParamTable()) {
    EXPECT_EQ(spec.get(load.config->detector), spec.get(config.detector)) << spec.key;
  }
}

TEST(Config, UnknownKeySuggestsTheRightOne) {
  const auto load =
      ParseConfig(R"({"lintel_config_version": 1, "params": {"vertical": {"hough_min_vote": 30}}})",
                  "a.json", Config{});
  EXPECT_FALSE(load.config);
  EXPECT_NE(Joined(load).find("a.json: params.vertical.hough_min_vote: unknown parameter (did you "
                              "mean 'vertical.hough_min_votes'?)"),
            std::string::npos)
      << Joined(load);
}

TEST(Config, WrongTypeAndOutOfRangeAreAllReported) {
  const auto load = ParseConfig(R"({"lintel_config_version": 1, "params": {
      "vertical": {"edge_threshold": "high", "min_length": 1000},
      "match": {"border_jambs": 3}}})",
                                "b.json", Config{});
  EXPECT_FALSE(load.config);
  const std::string all = Joined(load);
  EXPECT_NE(all.find("b.json: params.vertical.edge_threshold: expected an integer, got string"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("params.vertical.min_length: value 1000 is out of range [5, 240]"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("params.match.border_jambs: expected a boolean"), std::string::npos) << all;
}

TEST(Config, SyntaxErrorNamesLineAndColumn) {
  const auto load =
      ParseConfig("{\n  \"lintel_config_version\": 1,\n  \"params\": {,}\n}", "c.json", Config{});
  EXPECT_FALSE(load.config);
  EXPECT_NE(Joined(load).find("c.json: not valid JSON at line 3"), std::string::npos)
      << Joined(load);
}

TEST(Config, VersionAndUnknownTopLevelKeys) {
  EXPECT_NE(Joined(ParseConfig(R"({"params": {}})", "d.json", Config{})).find("missing"),
            std::string::npos);
  EXPECT_NE(Joined(ParseConfig(R"({"lintel_config_version": 7})", "d.json", Config{}))
                .find("unsupported version 7"),
            std::string::npos);
  EXPECT_NE(Joined(ParseConfig(R"({"lintel_config_version": 1, "colour": 1})", "d.json", Config{}))
                .find("colour: unknown key"),
            std::string::npos);
}

TEST(Config, PresetKeyAndPartialFilesApplyOnTopOfBase) {
  const auto load = ParseConfig(
      R"({"lintel_config_version": 1, "preset": "thesis", "params": {"vertical": {"min_length": 50}}})",
      "e.json", Config{});
  ASSERT_TRUE(load.config) << Joined(load);
  EXPECT_EQ(load.config->detector.vertical.min_length, 50);
  EXPECT_EQ(load.config->detector.vertical.extractor, Extractor::kHough);
}

TEST(Config, OverrideIsCheckedAndLeavesParamsOnError) {
  DetectorParams p;
  std::string error;
  EXPECT_TRUE(ApplyOverride("vertical.edge_threshold=20", &p, &error));
  EXPECT_EQ(p.vertical.edge_threshold, 20);
  EXPECT_FALSE(ApplyOverride("vertical.edge_threshold=300", &p, &error));
  EXPECT_EQ(p.vertical.edge_threshold, 20);
  EXPECT_NE(error.find("out of range"), std::string::npos);
  EXPECT_FALSE(ApplyOverride("vertical.edge_treshold=20", &p, &error));
  EXPECT_NE(error.find("did you mean 'vertical.edge_threshold'"), std::string::npos) << error;
  EXPECT_FALSE(ApplyOverride("novalue", &p, &error));
  EXPECT_FALSE(ApplyOverride("match.min_aspect=9", &p, &error)) << "min_aspect > max_aspect";
}

// A failed save over an existing config (a full disk) is in output_safety_test.cc.
TEST(Config, SaveIsAtomicAndAFailedSaveLeavesNoTemporary) {
  const test::TempDir tmp("cfg");
  const std::filesystem::path& dir = tmp.path();
  const std::string path = (dir / "config.json").string();
  Config config;
  std::string error;
  ASSERT_TRUE(SaveConfigFile(path, config, &error)) << error;
  const auto load = LoadConfigFile(path, Config{});
  ASSERT_TRUE(load.config) << Joined(load);
  // A directory where the file should be: the save fails and leaves no temporary behind.
  const std::string blocked = (dir / "sub").string();
  std::filesystem::create_directories(std::filesystem::path(blocked) / "x");
  EXPECT_FALSE(SaveConfigFile(blocked, config, &error));
  EXPECT_NE(error.find(blocked), std::string::npos);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u) << "temporary file left behind";
}

}  // namespace
}  // namespace lintel
