// Detection quality on the shared DoorDetect development set (skipped when it is absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/camera_frame.h"
#include "core/eval.h"
#include "core/frame_source.h"
#include "core/param_table.h"
#include "core/pipeline.h"
#include "core/result_json.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

EvalSummary Evaluate(Preset preset) {
  const std::string root = std::string(LINTEL_SHARED_DATA_DIR) + "/doors";
  EvalSummary summary;
  for (const std::string& path : ListImages(root + "/images")) {
    const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    std::string error;
    const auto labels = LoadYoloLabels(root + "/labels/" + fs::path(path).stem().string() + ".txt",
                                       image.size(), &error);
    EXPECT_TRUE(labels) << error;
    if (!labels) continue;
    const CameraFrame camera = ToCameraFrame(image, FrameFit::kFit);
    const FrameResult r = DetectDoorways(camera.image, MakePreset(preset));
    summary.Add(
        ScoreImage(DoorBoxesInSource(r, {camera.to_source_x, camera.to_source_y}), *labels, 0.3));
  }
  return summary;
}

class DoorsDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(std::string(LINTEL_SHARED_DATA_DIR) + "/doors/images")) {
      GTEST_SKIP() << "SKIPPED: " << LINTEL_SHARED_DATA_DIR << "/doors not present";
    }
  }
};

TEST_F(DoorsDataset, DefaultPresetReachesRecallAndPrecisionTargets) {
  const EvalSummary s = Evaluate(Preset::kDefault);
  EXPECT_EQ(s.images, 133);
  EXPECT_GE(s.Recall(), 0.30);
  EXPECT_GE(s.Precision(), 0.30);
}

TEST_F(DoorsDataset, ThesisPresetStaysNearThePublishedPortsFigures) {
  // A faithful port measured recall 0.08 and precision 0.20; ours lands near it.
  const EvalSummary s = Evaluate(Preset::kThesis);
  EXPECT_GE(s.Recall(), 0.02);
  EXPECT_LE(s.Recall(), 0.15);
  EXPECT_LE(s.Precision(), 0.30);
}

}  // namespace
}  // namespace lintel
