// Video labels (core/eval/video_labels.h): the real corridor's format read and written back, every
// kind of bad line named with its line number and nothing loaded from a bad file; per-frame
// scoring; and the leaf cue (core/detect/leaf_match.h) on drawn side doors.
#include "core/eval/video_labels.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/detect/leaf_match.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/eval/label_edit.h"
#include "core/params/param_table.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

constexpr const char* kGood =
    R"({"frame": 0, "doors": [{"bbox": [78, 12, 153, 435], "visible": "full", "near": "yes"}, {"bbox": [250, 122, 263, 240], "visible": "full", "near": "no"}], "distractors": [{"bbox": [305, 148, 360, 197], "type": "corridor_end"}]}
{"frame": 15, "doors": [{"bbox": [0, 60, 27, 360], "visible": "partial", "near": "yes"}], "distractors": []}

{"frame": 30}
)";

TEST(VideoLabels, ReadsTheCorridorFormatAndWritesItBack) {
  std::string error;
  const auto labels = ParseVideoLabels(kGood, "dev.jsonl", &error);
  ASSERT_TRUE(labels) << error;
  ASSERT_EQ(labels->size(), 3u);
  const VideoFrameLabels& f = (*labels)[0];
  EXPECT_EQ(f.frame, 0);
  ASSERT_EQ(f.doors.size(), 2u);
  EXPECT_EQ(f.doors[0].box, cv::Rect2f(78, 12, 76, 424));  // inclusive corners
  EXPECT_TRUE(f.doors[0].Required());
  EXPECT_FALSE(f.doors[1].Required());
  EXPECT_EQ(f.distractors[0].type, "corridor_end");
  EXPECT_FALSE((*labels)[1].doors[0].full);
  EXPECT_TRUE((*labels)[2].doors.empty());
  const auto again = ParseVideoLabels(VideoLabelsToJsonl(*labels), "again", &error);
  ASSERT_TRUE(again) << error;
  ASSERT_EQ(again->size(), 3u);
  EXPECT_EQ((*again)[0].doors[0].box, f.doors[0].box);
  EXPECT_EQ((*again)[1].doors[0].full, false);
  EXPECT_EQ((*again)[0].distractors[0].type, "corridor_end");
}

TEST(VideoLabels, ABadLineIsNamedAndNothingIsLoaded) {
  const std::string good = "{\"frame\": 0, \"doors\": []}\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{\"frame\": 3, \"doors\": [}", "dev.jsonl:2: not valid JSON"},
      {"{\"frame\": 3, \"dors\": []}", "dev.jsonl:2: unknown key \"dors\""},
      {"{\"frame\": 3, \"doors\": [{\"bbox\": [10, 10, 5, 40]}]}",
       "dev.jsonl:2: doors[0]: bbox has x1 < x0"},
      {"{\"frame\": 3, \"doors\": [{\"bbox\": [1, 2, 3]}]}", "dev.jsonl:2: doors[0]: bbox must be"},
      {"{\"frame\": 3, \"doors\": [{\"bbox\": [1, 2, 3, 4.5]}]}", "whole pixels"},
      {"{\"frame\": 3, \"doors\": [{\"bbox\": [1, 2, 3, 4], \"visible\": \"most\"}]}",
       "full or partial"},
      {"{\"frame\": 3, \"distractors\": [{\"bbox\": [1, 2, 3, 4]}]}",
       "dev.jsonl:2: distractors[0]"},
      {"{\"frame\": 0, \"doors\": []}", "dev.jsonl:2: frame 0 after frame 0: lines must be sorted"},
      {"{\"frame\": -1}", "\"frame\" must be a whole number"},
      {"{\"frame\": 1e309}", "number overflow"},
      {"{\"frame\": 4, \"frame\": 5}", "is given twice"},
      {"[1, 2]", "each line must be a JSON object"},
  };
  for (const auto& [line, want] : bad) {
    std::string error;
    EXPECT_FALSE(ParseVideoLabels(good + line + "\n" + good, "dev.jsonl", &error)) << line;
    EXPECT_NE(error.find(want), std::string::npos) << line << " -> " << error;
  }
  std::string error;
  EXPECT_FALSE(LoadVideoLabels("/nonexistent/labels.jsonl", &error));
  EXPECT_NE(error.find("cannot open labels file"), std::string::npos) << error;
}

TEST(VideoLabels, ScoringCountsNearFullDoorsAndGroupsFalsePositivesByDistractor) {
  std::string error;
  const auto labels = ParseVideoLabels(kGood, "dev.jsonl", &error);
  ASSERT_TRUE(labels) << error;
  const VideoFrameLabels& f = (*labels)[0];
  const std::vector<cv::Rect2f> detections = {
      {80, 20, 70, 400},    // the near door
      {80, 20, 70, 400},    // again: the door is taken, so this one is false (background)
      {249, 120, 16, 122},  // the far door: matched, but not required
      {300, 140, 70, 70},   // the corridor's end
  };
  const VideoFrameScore s = ScoreVideoFrame(detections, f, 0.3, 0.1);
  EXPECT_EQ(s.required, 1);
  EXPECT_EQ(s.detection_door, (std::vector<int>{0, -1, 1, -1}));
  EXPECT_EQ(s.detection_distractor[1], -1);
  EXPECT_EQ(s.detection_distractor[3], 0);
  EXPECT_TRUE(s.missed.empty());
  const VideoFrameScore none = ScoreVideoFrame({}, f, 0.3, 0.1);
  EXPECT_EQ(none.missed, (std::vector<int>{0}));
}

// A near side door seen obliquely, drawn: a dark leaf on a white wall between a tall near jamb
// and a shorter far one, its lintel above the top of the frame (as near doors' are).
cv::Mat SideDoor(bool dark_leaf, int top_left = -40, int top_right = -10) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(215, 215, 215));
  cv::rectangle(img, {0, 400}, {639, 479}, cv::Scalar(170, 170, 170), cv::FILLED);  // floor
  const std::vector<cv::Point> leaf = {{300, top_left}, {350, top_right}, {350, 340}, {300, 430}};
  cv::fillConvexPoly(img, leaf, dark_leaf ? cv::Scalar(45, 40, 50) : cv::Scalar(235, 235, 235));
  cv::Mat noise(img.size(), img.type());
  cv::randn(noise, 0, 3);
  img += noise;
  return img;
}

TEST(LeafMatch, FindsASideDoorWithNoLintelThatTheThesisMisses) {
  const cv::Mat door = SideDoor(true);
  const FrameResult found = DetectDoorways(door, MakePreset(Preset::kDefault));
  ASSERT_FALSE(found.doors.empty());
  const cv::Rect2f box(found.doors[0].bbox.x * 2, found.doors[0].bbox.y * 2,
                       found.doors[0].bbox.width * 2,
                       found.doors[0].bbox.height * 2);  // working px -> frame px
  EXPECT_NEAR(box.x, 300, 8);
  EXPECT_NEAR(box.x + box.width, 350, 8);
  EXPECT_LT(box.y, 12);  // from the frame's top
  EXPECT_NEAR(box.y + box.height, 430, 12);
  EXPECT_EQ(found.doors[0].cue, DoorCandidate::Cue::kLeaf) << "the cue that found it is reported";
  EXPECT_EQ(FrameResultJson(found, "side", 0, "", {}).at("doors").at(0).at("cue"), "leaf");
  EXPECT_TRUE(DetectDoorways(door, MakePreset(Preset::kThesis)).doors.empty());
  DetectorParams off = MakePreset(Preset::kDefault);
  off.leaf.enabled = false;
  EXPECT_TRUE(DetectDoorways(door, off).doors.empty()) << "without the leaf cue nothing finds it";
}

TEST(LeafMatch, ALeafLikeTheWallOrAboveTheHorizonIsNotADoor) {
  // The same outline, but as light as the wall: two edges, nothing between them.
  EXPECT_TRUE(DetectDoorways(SideDoor(false), MakePreset(Preset::kDefault)).doors.empty());
  // The cue itself, on given jambs: a dark leaf spanning the middle row is a doorway; the same
  // leaf entirely above it (a picture frame on the wall) is not, unless the rule is off; a
  // leaf as bright as the wall never is.
  auto leaves = [](int top, int bottom, uchar leaf, double horizon_row) {
    cv::Mat w(240, 320, CV_8U, cv::Scalar(200));
    // 20 px wide: tall and narrow (height / width 5 to 10) like a door seen edge-on.
    w(cv::Range(top, bottom), cv::Range(150, 170)).setTo(leaf);
    LeafOptions o;
    o.horizon_row = horizon_row;
    cv::Mat integral;
    cv::integral(w, integral, CV_64F);
    return FindLeaves(integral,
                      {{{150, float(bottom)}, {150, float(top)}},
                       {{170, float(bottom)}, {170, float(top)}}},
                      o)
        .size();
  };
  EXPECT_EQ(leaves(20, 220, 50, 120), 1u);
  EXPECT_EQ(leaves(10, 110, 50, 120), 0u);
  EXPECT_EQ(leaves(10, 110, 50, -1), 1u);
  EXPECT_EQ(leaves(20, 220, 200, 120), 0u);
  {
    // As wide as a door seen head-on (200 / 60 = 3.3): the lintel cue's, not a leaf.
    cv::Mat w(240, 320, CV_8U, cv::Scalar(200));
    w(cv::Range(20, 220), cv::Range(150, 210)).setTo(50);
    cv::Mat integral;
    cv::integral(w, integral, CV_64F);
    LeafOptions o;
    o.horizon_row = 120;
    EXPECT_TRUE(
        FindLeaves(integral, {{{150, 220}, {150, 20}}, {{210, 220}, {210, 20}}}, o).empty());
  }
  // A dark strip between the wall and something darker still (a picture's frame, a casing):
  // darker than the wall on one side, brighter than the other, so not a leaf.
  {
    cv::Mat w(240, 320, CV_8U, cv::Scalar(200));
    w(cv::Range(20, 220), cv::Range(150, 180)).setTo(60);
    w(cv::Range(20, 220), cv::Range(183, 240)).setTo(30);
    cv::Mat integral;
    cv::integral(w, integral, CV_64F);
    LeafOptions o;
    o.horizon_row = 120;
    EXPECT_TRUE(
        FindLeaves(integral, {{{150, 220}, {150, 20}}, {{180, 220}, {180, 20}}}, o).empty());
  }
  // The measured levels themselves.
  cv::Mat working(240, 320, CV_8U, cv::Scalar(200));
  working(cv::Rect(150, 20, 30, 200)).setTo(50);
  cv::Mat integral;
  cv::integral(working, integral, CV_64F);
  const LeafLevels l = MeasureLeaf(integral, {{150, 220}, {150, 20}}, {{180, 220}, {180, 20}}, 0.5);
  EXPECT_NEAR(l.leaf, 50, 1);
  EXPECT_NEAR(l.left_wall, 200, 1);
  EXPECT_NEAR(l.Contrast(), 0.75, 0.01);
  const LeafLevels edge = MeasureLeaf(integral, {{1, 220}, {1, 20}}, {{30, 220}, {30, 20}}, 0.5);
  EXPECT_LT(edge.left_wall, 0) << "a wall strip outside the image is not measured";
  // A strip cut by the edge but with more than a quarter of it inside is measured on that part.
  const LeafLevels cut = MeasureLeaf(integral, {{10, 220}, {10, 20}}, {{50, 220}, {50, 20}}, 0.5);
  EXPECT_NEAR(cut.left_wall, 200, 1) << "strip 20 px wide from x = -15: 5 px inside";
}

TEST(LabelEdit, HitsTheEdgeGrabbedAndTheSmallestBoxInside) {
  VideoFrameLabels f;
  f.doors.push_back(ProposeDoor({100, 100, 200, 300}));  // x 100-299, y 100-399
  f.doors.push_back(ProposeDoor({150, 150, 40, 40}));    // inside the first
  f.distractors.push_back({{400, 100, 50, 50}, "bulletin_board"});
  EXPECT_EQ(HitLabel(f, {160, 160}, 3), (LabelHit{LabelHit::Kind::kDoor, 1, 0}));
  EXPECT_EQ(HitLabel(f, {120, 250}, 3), (LabelHit{LabelHit::Kind::kDoor, 0, 0}));
  EXPECT_EQ(HitLabel(f, {301, 250}, 3), (LabelHit{LabelHit::Kind::kDoor, 0, LabelHit::kRight}));
  EXPECT_EQ(HitLabel(f, {99, 399}, 3),
            (LabelHit{LabelHit::Kind::kDoor, 0, LabelHit::kLeft | LabelHit::kBottom}));
  EXPECT_EQ(HitLabel(f, {420, 120}, 3), (LabelHit{LabelHit::Kind::kDistractor, 0, 0}));
  EXPECT_EQ(HitLabel(f, {50, 50}, 3).kind, LabelHit::Kind::kNone);
  EXPECT_TRUE(ProposeDoor({0, 0, 10, 150}).near);
  EXPECT_FALSE(ProposeDoor({0, 0, 10, 149}).near);
}

TEST(LabelEdit, DragsResizesAndSnapsBoxes) {
  const cv::Rect2f b(100, 100, 50, 200);
  EXPECT_EQ(DragBox(b, 0, {10, -5}), cv::Rect2f(110, 95, 50, 200));
  EXPECT_EQ(DragBox(b, LabelHit::kRight, {20, 0}), cv::Rect2f(100, 100, 70, 200));
  // The left edge dragged past the right one: the box turns over, it does not go negative.
  EXPECT_EQ(DragBox(b, LabelHit::kLeft, {80, 0}), cv::Rect2f(150, 100, 30, 200));
  EXPECT_EQ(BoxFromCorners({120, 300}, {100, 100}), cv::Rect2f(100, 100, 21, 201));
  EXPECT_EQ(BoxFromCorners({-20, -5}, {700, 600}, {640, 480}), cv::Rect2f(0, 0, 640, 480));
  // A candidate reaching above the image (its lintel extrapolated) becomes a label inside it.
  EXPECT_EQ(ClipToImage({518, -5, 90, 483}, {640, 480}), cv::Rect2f(518, 0, 90, 478));
  EXPECT_EQ(ClipToImage({10, 20, 30, 40}, {640, 480}), cv::Rect2f(10, 20, 30, 40));
  EXPECT_EQ(ClipToImage({-5, -5, 30, 40}, {}), cv::Rect2f(-5, -5, 30, 40));
  // Corners 10.4-39.6 and 20.6-59.6 round to 10-40 and 21-60.
  EXPECT_EQ(SnapToPixels({10.4f, 20.6f, 30.2f, 40.f}), cv::Rect2f(10, 21, 31, 40));
}

TEST(LabelEdit, YoloRoundTripAndWhatItCannotHold) {
  VideoFrameLabels f;
  f.frame = 4;
  f.doors.push_back(ProposeDoor({100, 50, 200, 400}));
  f.distractors.push_back({{10, 10, 40, 80}, "cabinet_door"});
  std::string error;
  const auto text = ToYoloText(f, {1000, 800}, &error);
  ASSERT_TRUE(text) << error;
  EXPECT_EQ(*text,
            "0 0.200000 0.312500 0.200000 0.500000\n2 0.030000 0.062500 0.040000 0.100000\n");
  const test::TempDir tmp("label_edit");
  const std::string path = tmp / "yolo.txt";
  std::ofstream(path) << *text;
  const auto boxes = LoadYoloLabels(path, {1000, 800}, &error);
  ASSERT_TRUE(boxes) << error;
  const VideoFrameLabels back = FromYoloBoxes(4, *boxes);
  ASSERT_EQ(back.doors.size(), 1u);
  EXPECT_NEAR(back.doors[0].box.x, 100, 0.01);
  EXPECT_NEAR(back.doors[0].box.height, 400, 0.01);
  ASSERT_EQ(back.distractors.size(), 1u);
  EXPECT_EQ(back.distractors[0].type, "cabinet_door");
  EXPECT_EQ(YoloClassOf("handle"), 1);  // DoorDetect's class 1
  EXPECT_STREQ(DistractorTypeOfYoloClass(1), "handle");
  f.distractors.push_back({{10, 10, 40, 80}, "corridor_end"});
  EXPECT_FALSE(ToYoloText(f, {1000, 800}, &error));
  EXPECT_NE(error.find("corridor_end"), std::string::npos) << error;
  std::filesystem::remove(path);
}

TEST(LabelEdit, ALabelSetKnowsLabelledFramesAndSavesAtomically) {
  LabelSet set;
  VideoFrameLabels a;
  a.frame = 30;
  set.Set(a);  // labelled, with nothing in it
  a.frame = 10;
  a.doors.push_back(ProposeDoor({1, 2, 30, 200}));
  set.Set(a);
  EXPECT_TRUE(set.Has(30));
  EXPECT_FALSE(set.Has(20));
  EXPECT_EQ(set.Next(10), 30);
  EXPECT_EQ(set.Previous(30), 10);
  EXPECT_FALSE(set.Previous(10));
  EXPECT_EQ(set.Next(15), 30);
  const test::TempDir tmp("label_set");
  const std::string path = tmp / "set.jsonl";
  std::string error;
  ASSERT_TRUE(set.SaveJsonl(path, &error)) << error;
  const auto back = LabelSet::LoadJsonl(path, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->size(), 2);
  EXPECT_TRUE(back->Get(30).doors.empty());
  EXPECT_EQ(back->Get(10).doors[0].box, cv::Rect2f(1, 2, 30, 200));
  EXPECT_FALSE(set.SaveJsonl("/nonexistent-dir/x.jsonl", &error));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lintel
