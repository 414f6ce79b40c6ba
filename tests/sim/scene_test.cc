// Scene files: validation with precise messages, and the built-in scenes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/sim/scene_json.h"

namespace lintel::sim {
namespace {

std::string Errors(const SceneLoad& load) {
  std::string all;
  for (const std::string& e : load.errors) all += e + "\n";
  return all;
}

TEST(SceneJson, EveryBuiltinSceneRoundTripsThroughItsJson) {
  for (const std::string& name : BuiltinSceneNames()) {
    const Scene scene = *BuiltinScene(name);
    const std::string json = SceneToJson(scene);
    const SceneLoad load = ParseScene(json, name);
    ASSERT_TRUE(load.scene) << name << ": " << Errors(load);
    EXPECT_EQ(SceneToJson(*load.scene), json) << name;
  }
  EXPECT_GE(BuiltinSceneNames().size(), 10u);
}

TEST(SceneJson, ValueOutOfRangeNamesTheItemAndTheRange) {
  const SceneLoad load = ParseScene(
      R"({"lintel_scene_version": 1, "doors": [{"at": 2}, {"at": 5, "width": 3.5}]})", "my.json");
  ASSERT_FALSE(load.scene);
  ASSERT_EQ(load.errors.size(), 1u) << Errors(load);
  EXPECT_EQ(load.errors[0], "my.json: doors[1].width: 3.5 is outside [0.5, 2.5] m");
}

TEST(SceneJson, UnknownKeyGetsASuggestion) {
  const SceneLoad load =
      ParseScene(R"({"lintel_scene_version": 1, "corridor": {"widht": 2.0}})", "s.json");
  ASSERT_FALSE(load.scene);
  EXPECT_EQ(load.errors.at(0), "s.json: corridor.widht: unknown key (did you mean 'width'?)");
}

TEST(SceneJson, WrongTypesEnumsAndColoursAreExplained) {
  const SceneLoad load = ParseScene(R"({"lintel_scene_version": 1,
    "doors": [{"at": "three"}, {"at": 6, "leaf": "half"}],
    "corridor": {"wall_colour": [300, 0, 0]}})",
                                    "s.json");
  ASSERT_FALSE(load.scene);
  const std::string all = Errors(load);
  EXPECT_NE(all.find("doors[0].at: expected a number, got string"), std::string::npos) << all;
  EXPECT_NE(
      all.find(R"(doors[1].leaf: unknown value "half" (expected one of "closed", "open", "ajar"))"),
      std::string::npos)
      << all;
  EXPECT_NE(all.find("corridor.wall_colour: expected [r, g, b] with integers 0-255"),
            std::string::npos)
      << all;
}

TEST(SceneJson, SyntaxErrorGivesLineAndColumn) {
  const SceneLoad load =
      ParseScene("{\n  \"lintel_scene_version\": 1,\n  \"doors\": [,]\n}", "s.json");
  ASSERT_FALSE(load.scene);
  EXPECT_EQ(load.errors.at(0), "s.json: not valid JSON at line 3, column 13");
}

TEST(SceneJson, GeometryThatCannotBeBuiltIsRefused) {
  const SceneLoad load = ParseScene(R"({"lintel_scene_version": 1,
    "doors": [{"wall": "left", "at": 3.0}, {"wall": "left", "at": 3.5}],
    "path": {"start": 5, "end": 4}})",
                                    "s.json");
  ASSERT_FALSE(load.scene);
  const std::string all = Errors(load);
  EXPECT_NE(all.find("doors[1]: overlaps doors[0] on the left wall"), std::string::npos) << all;
  EXPECT_NE(all.find("path.end: must be greater than path.start"), std::string::npos) << all;
}

TEST(SceneJson, MissingVersionAndUnknownBuiltinAreReported) {
  EXPECT_NE(Errors(ParseScene("{}", "s.json")).find("lintel_scene_version: missing"),
            std::string::npos);
  const SceneLoad unknown = ResolveScene("coridor");
  ASSERT_FALSE(unknown.scene);
  EXPECT_NE(Errors(unknown).find("no such built-in scene"), std::string::npos);
}

TEST(SceneDocs, CheckedInReferenceMatchesTheFormat) {
  std::ifstream in(std::string(LINTEL_FIXTURES_DIR) + "/../../docs/sim-scenes.md");
  ASSERT_TRUE(in) << "docs/sim-scenes.md missing: regenerate with lintel --scene-docs";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), SceneDocs()) << "regenerate: lintel --scene-docs > docs/sim-scenes.md";
  EXPECT_NE(SceneDocs().find("| `doors[].width` | number | 0.5 to 2.5 m | 0.91 |"),
            std::string::npos);
}

}  // namespace
}  // namespace lintel::sim
