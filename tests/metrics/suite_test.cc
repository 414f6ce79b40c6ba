// Stills labels, suites of buildings and their per-building tally; the committed buildings'
// labels agree with their manifest.
#include "core/metrics/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "core/eval/stills_labels.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

TEST(StillsLabels, ReadsBackWhatItWritesAndNamesABadLine) {
  const std::string text =
      R"({"image": "a.jpg", "repository": "o/r", "commit": "c", "path": "p/a.jpg", "md5": "m", "rotate": 90, "width": 640, "height": 360, "doors": [{"bbox": [10, 20, 60, 300], "visible": "full"}], "distractors": [{"bbox": [100, 0, 200, 100], "type": "cabinet"}]})"
      "\n"
      R"({"image": "b.jpg", "width": 312, "height": 416, "doors": [{"bbox": [1, 1, 50, 100]}]})"
      "\n";
  std::string error;
  const auto stills = ParseStillsLabels(text, "t.jsonl", &error);
  ASSERT_TRUE(stills) << error;
  ASSERT_EQ(stills->size(), 2u);
  const StillLabels& a = (*stills)[0];
  EXPECT_EQ(a.rotate, 90);
  EXPECT_EQ(a.repository, "o/r");
  ASSERT_EQ(a.labels.doors.size(), 1u);
  // Near from the image's height: 281 rows of 360 is near; 100 of 416 is not (130 would be).
  EXPECT_TRUE(a.labels.doors[0].near);
  EXPECT_FALSE((*stills)[1].labels.doors[0].near);
  EXPECT_EQ(a.labels.distractors[0].type, "cabinet");
  const auto again = ParseStillsLabels(StillsLabelsToJsonl(*stills), "again", &error);
  ASSERT_TRUE(again) << error;
  EXPECT_EQ(StillsLabelsToJsonl(*again), StillsLabelsToJsonl(*stills));

  EXPECT_FALSE(ParseStillsLabels(R"({"image": "a.jpg", "width": 640, "height": 360, "rotate": 45})",
                                 "r.jsonl", &error));
  EXPECT_NE(error.find("r.jsonl:1: \"rotate\""), std::string::npos) << error;
  EXPECT_FALSE(ParseStillsLabels(
      "{\"image\": \"a.jpg\", \"width\": 64, \"height\": 64}\n{\"image\": \"a.jpg\", \"width\": "
      "64, \"height\": 64}\n",
      "d.jsonl", &error));
  EXPECT_NE(error.find("d.jsonl:2: \"a.jpg\" is labelled twice"), std::string::npos) << error;
  EXPECT_FALSE(ParseStillsLabels(
      R"({"image": "a.jpg", "width": 64, "height": 64, "doors": [{"bbox": [0, 0, 80, 10]}]})",
      "o.jsonl", &error));
  EXPECT_NE(error.find("leaves the 64x64 image"), std::string::npos) << error;
}

TEST(StillsLabels, AStillIsTurnedUprightAndUnstretched) {
  cv::Mat stored(40, 20, CV_8UC3, cv::Scalar(0, 0, 0));
  stored(cv::Rect(0, 0, 20, 5)) = cv::Scalar(255, 255, 255);  // a white top edge
  StillLabels s;
  s.rotate = 90;  // clockwise: the top edge becomes the right edge
  s.width = 40;
  s.height = 20;
  cv::Mat up = UprightStill(stored, s);
  ASSERT_EQ(up.size(), cv::Size(40, 20));
  EXPECT_GT(up.at<cv::Vec3b>(10, 38)[0], 200);
  EXPECT_LT(up.at<cv::Vec3b>(10, 1)[0], 50);
  s.rotate = 0;
  s.width = 15;  // a stretched square shown at 3:4
  s.height = 20;
  up = UprightStill(cv::Mat(20, 20, CV_8UC3, cv::Scalar(9, 9, 9)), s);
  EXPECT_EQ(up.size(), cv::Size(15, 20));
}

// A suite of two buildings, one of whose sets is not here: scored building by building, the
// missing one skipped with its reason, the worst building named.
TEST(Suite, ScoresBuildingByBuildingAndSaysWhatIsSkipped) {
  test::TempDir dir("suite");
  fs::create_directories(dir.path() / "ours");
  // Building A: a drawn doorway the detector finds, stored on its side.
  const auto door = test::DrawDoor();
  cv::Mat side;
  cv::rotate(door.frame, side, cv::ROTATE_90_COUNTERCLOCKWISE);  // rotate 90 cw undoes it
  cv::imwrite(dir / "ours/door.png", side);
  cv::imwrite(dir / "ours/blank.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(200, 200, 200)));
  std::ostringstream stills;  // the default door: jambs at 220 and 420, 90 to 440
  stills
      << R"({"image": "door.png", "rotate": 90, "width": 640, "height": 480, "doors": [{"bbox": [)"
      << int(door.left_top.x) << ", " << int(door.left_top.y) << ", " << int(door.right_bottom.x)
      << ", " << int(door.right_bottom.y) << R"(], "visible": "full", "near": "yes"}]})"
      << "\n"
      << R"({"image": "blank.png", "width": 640, "height": 480})"
      << "\n";
  std::ofstream(dir / "ours.stills.jsonl") << stills.str();
  std::ofstream(dir / "s.json") << R"({"lintel_suite_version": 1,
    "defaults": {"HERE": "."},
    "sets": [{"building": "A", "stills": "ours.stills.jsonl", "images": "${HERE}/ours"},
             {"building": "B", "stills": "missing.stills.jsonl", "images": "ours"}]})";
  std::string error;
  const auto suite = LoadSuite(dir / "s.json", &error);
  ASSERT_TRUE(suite) << error;
  EXPECT_EQ(suite->Buildings(), (std::vector<std::string>{"A", "B"}));
  EXPECT_TRUE(fs::path(suite->sets[0].source).is_absolute());
  const SuiteData data = LoadSuiteData(*suite, FrameFit::kFit, {});
  ASSERT_EQ(data.sets.size(), 1u);
  ASSERT_EQ(data.skipped.size(), 1u);
  EXPECT_NE(data.skipped[0].find("B: SKIPPED"), std::string::npos) << data.skipped[0];
  const SuiteMetrics m = EvaluateSuite(data, DetectorParams{}, EvalRules{});
  ASSERT_EQ(m.buildings.size(), 1u);
  EXPECT_EQ(m.buildings[0].first, "A");
  EXPECT_EQ(m.buildings[0].second.items, 2);
  EXPECT_EQ(m.buildings[0].second.doors, 1);
  EXPECT_EQ(m.buildings[0].second.true_positives, 1) << "the upright doorway is found";
  EXPECT_EQ(m.worst_recall, "A");
  EXPECT_EQ(m.pooled.items, 2);

  std::ofstream(dir / "bad.json") << R"({"lintel_suite_version": 1, "sets": [{"building": "C",
    "stills": "${NOT_SET_ANYWHERE_42}/x.jsonl", "images": "."}]})";
  EXPECT_FALSE(LoadSuite(dir / "bad.json", &error));
  EXPECT_NE(error.find("${NOT_SET_ANYWHERE_42} is not set"), std::string::npos) << error;
}

// A video set's "frames" is [first, last] of frame numbers, first <= last; anything else is
// refused, naming the set, before anything is loaded.
TEST(Suite, AVideoSetsFramesAreFirstThenLast) {
  test::TempDir dir("suite-frames");
  auto load = [&](const std::string& frames, std::string* error) {
    std::ofstream(dir / "s.json") << R"({"lintel_suite_version": 1, "sets": [{"building": "V",
      "video": "walk.mp4", "labels": "walk.jsonl", "frames": )" +
                                         frames + "}]}";
    return LoadSuite(dir / "s.json", error);
  };
  std::string error;
  const auto good = load("[0, 239]", &error);
  ASSERT_TRUE(good) << error;
  EXPECT_EQ(good->sets[0].first, 0);
  EXPECT_EQ(good->sets[0].last, 239);
  ASSERT_TRUE(load("[7, 7]", &error)) << error;
  for (const char* bad : {"[239, 0]", "[5]", "[1, 2, 3]", "[-1, 3]", "[\"a\", 2]", "7"}) {
    error.clear();
    EXPECT_FALSE(load(bad, &error)) << bad;
    EXPECT_NE(error.find("\"frames\" is [first, last]"), std::string::npos) << bad << ": " << error;
  }
}

// Every committed stills line is in the manifest the fetch script reads, with the same
// repository, commit, path and md5, so what is fetched is what was labelled.
TEST(Buildings, TheLabelsAgreeWithTheManifest) {
  const fs::path root =
      fs::path(LINTEL_FIXTURES_DIR).parent_path().parent_path() / "resources/buildings";
  std::ifstream manifest(root / "manifest.tsv");
  ASSERT_TRUE(manifest) << root;
  std::set<std::string> rows;
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#') rows.insert(line);
  int checked = 0;
  for (const char* name : {"ucsc", "haifa", "deepdoors2"}) {
    std::string error;
    const auto stills =
        LoadStillsLabels((root / (std::string(name) + ".stills.jsonl")).string(), &error);
    ASSERT_TRUE(stills) << error;
    for (const StillLabels& s : *stills) {
      const std::string row = s.repository + "\t" + s.commit + "\t" + s.path + "\t" + s.md5 + "\t" +
                              name + "/" + s.image;
      EXPECT_TRUE(rows.count(row)) << row;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1600);
}

}  // namespace
}  // namespace lintel
