// The parameter table: defaults, presets, ranges, suggestions.
#include "core/params/param_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace lintel {
namespace {

TEST(ParamTable, DefaultPresetEqualsStructDefaults) {
  const DetectorParams from_struct;
  const DetectorParams from_table = MakePreset(Preset::kDefault);
  for (const ParamSpec& spec : ParamTable()) {
    EXPECT_EQ(spec.get(from_struct), spec.get(from_table)) << spec.key;
  }
}

TEST(ParamTable, KeysAreUniqueGroupedAndDefaultsInRange) {
  std::set<std::string_view> keys;
  for (const ParamSpec& spec : ParamTable()) {
    EXPECT_TRUE(keys.insert(spec.key).second) << "duplicate " << spec.key;
    EXPECT_NE(spec.key.find('.'), std::string_view::npos) << spec.key;
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    EXPECT_GE(spec.default_value, spec.min) << spec.key;
    EXPECT_LE(spec.default_value, spec.max) << spec.key;
    EXPECT_GE(spec.thesis_value, spec.min) << spec.key;
    EXPECT_LE(spec.thesis_value, spec.max) << spec.key;
    if (spec.type == ParamType::kEnum) {
      EXPECT_EQ(spec.max + 1, spec.enum_names.size()) << spec.key;
    }
  }
  EXPECT_TRUE(Validate(MakePreset(Preset::kDefault)).empty());
  EXPECT_TRUE(Validate(MakePreset(Preset::kThesis)).empty());
}

TEST(ParamTable, ThesisPresetHasAppendixAValues) {
  const DetectorParams t = MakePreset(Preset::kThesis);
  EXPECT_EQ(t.vertical.edge_op, VerticalEdgeOp::kLaplacian);
  EXPECT_EQ(t.vertical.edge_threshold, 32);
  EXPECT_EQ(t.vertical.hough_min_votes, 40);
  EXPECT_EQ(t.vertical.min_length, 40);
  EXPECT_EQ(t.vertical.max_gap, 4);
  EXPECT_EQ(t.vertical.max_x_drift, 4);
  EXPECT_EQ(t.vmerge.hgap, 2);
  EXPECT_EQ(t.vmerge.vgap, 7);
  EXPECT_EQ(t.vmerge.max_top_row, 85);
  EXPECT_TRUE(t.vmerge.thesis_lowest_top);
  EXPECT_EQ(t.horizontal.hough_min_votes, 10);
  EXPECT_EQ(t.horizontal.min_length, 15);
  EXPECT_EQ(t.horizontal.max_gap, 5);
  EXPECT_DOUBLE_EQ(t.horizontal.max_slope, 0.75);
  EXPECT_EQ(t.hmerge.hgap, 5);
  EXPECT_EQ(t.hmerge.vgap, 4);
  EXPECT_EQ(t.match.corner_distance, 13);
  EXPECT_EQ(t.match.min_jamb_separation, 12);
  EXPECT_FALSE(t.geometry.scale_with_image);
}

TEST(ParamTable, ParseChecksTypeAndRange) {
  const ParamSpec* votes = FindParam("vertical.hough_min_votes");
  ASSERT_NE(votes, nullptr);
  std::string error;
  EXPECT_EQ(votes->Parse("55", &error), 55.0);
  EXPECT_FALSE(votes->Parse("5.5", &error));
  EXPECT_NE(error.find("integer"), std::string::npos);
  EXPECT_FALSE(votes->Parse("999", &error));
  EXPECT_NE(error.find("out of range [1, 200]"), std::string::npos);
  EXPECT_FALSE(votes->Parse("lots", &error));
  const ParamSpec* op = FindParam("vertical.edge_op");
  EXPECT_EQ(op->Parse("laplacian", &error), 0.0);
  EXPECT_FALSE(op->Parse("canny", &error));
  EXPECT_NE(error.find("laplacian, sobel_x"), std::string::npos);
}

TEST(ParamTable, SuggestsNearbyKeys) {
  EXPECT_EQ(SuggestKey("vertical.hough_min_vote"), "vertical.hough_min_votes");
  EXPECT_EQ(SuggestKey("verticle.min_length"), "vertical.min_length");
  EXPECT_EQ(SuggestKey("completely.unrelated_words_here"), "");
}

TEST(ParamTable, MarkdownListsEveryKey) {
  const std::string md = ParamTableMarkdown();
  for (const ParamSpec& spec : ParamTable()) {
    std::string quoted = "`";  // appended, not "`" + key: GCC 12 warns falsely (-Wrestrict) on that
    quoted.append(spec.key).append("`");
    EXPECT_NE(md.find(quoted), std::string::npos) << spec.key;
  }
}

}  // namespace
}  // namespace lintel

namespace lintel {
namespace {

TEST(ParamDocs, CheckedInReferenceMatchesTheTable) {
  std::ifstream in(std::string(LINTEL_FIXTURES_DIR) + "/../../docs/parameters.md");
  ASSERT_TRUE(in) << "docs/parameters.md missing: regenerate with lintel --param-docs";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), ParamDocs()) << "regenerate: lintel --param-docs > docs/parameters.md";
}

}  // namespace
}  // namespace lintel
