// Frame sources: video through OpenCV's FFmpeg backend, image folders, bad inputs.
#include "core/sources/frame_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>

#include "core/sources/sim_source.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

class FrameSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("src");
    dir_ = tmp_->path();
  }
  void TearDown() override { tmp_.reset(); }

  // Writes `n` numbered frames (the frame number as a grey level) with FFmpeg.
  std::string WriteVideo(int n) {
    const std::string path = (dir_ / "clip.avi").string();
    cv::VideoWriter writer(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15,
                           cv::Size(640, 480));
    EXPECT_TRUE(writer.isOpened());
    for (int i = 0; i < n; ++i) writer.write(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(i * 10)));
    writer.release();
    return path;
  }

  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
};

TEST_F(FrameSourceTest, VideoFramesArriveInOrder) {
  std::string error;
  auto source = OpenFrameSource(WriteVideo(12), &error);
  ASSERT_TRUE(source) << error;
  EXPECT_EQ(source->FrameCount(), 12);
  int n = 0;
  for (FrameRead r = source->Read(); r.status == FrameRead::Status::kFrame; r = source->Read()) {
    EXPECT_EQ(r.index, n);
    EXPECT_NEAR(cv::mean(r.image)[0], n * 10, 3);
    ++n;
  }
  EXPECT_EQ(n, 12);
}

TEST_F(FrameSourceTest, TruncatedVideoReportsTheFrame) {
  const std::string path = WriteVideo(30);
  fs::resize_file(path, fs::file_size(path) / 2);
  std::string error;
  auto source = OpenFrameSource(path, &error);
  ASSERT_TRUE(source) << error;
  FrameRead r;
  int frames = 0;
  while ((r = source->Read()).status == FrameRead::Status::kFrame) ++frames;
  EXPECT_LT(frames, 30);
  ASSERT_EQ(r.status, FrameRead::Status::kError);
  EXPECT_NE(r.error.find(path + ": frame " + std::to_string(frames)), std::string::npos) << r.error;
}

TEST_F(FrameSourceTest, ImageFolderSkipsUnreadableImageAndGoesOn) {
  cv::imwrite((dir_ / "a.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(1)));
  std::ofstream(dir_ / "b.jpg") << "not a jpeg";
  cv::imwrite((dir_ / "c.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(2)));
  std::ofstream(dir_ / "notes.txt") << "ignored";
  std::string error;
  auto source = OpenFrameSource(dir_.string(), &error);
  ASSERT_TRUE(source) << error;
  EXPECT_EQ(source->FrameCount(), 3);
  EXPECT_EQ(source->Read().name, "a.png");
  const FrameRead bad = source->Read();
  EXPECT_EQ(bad.status, FrameRead::Status::kError);
  EXPECT_NE(bad.error.find("b.jpg: frame 1: cannot decode image"), std::string::npos);
  EXPECT_TRUE(source->CanContinueAfterError());
  EXPECT_EQ(source->Read().name, "c.png");
  EXPECT_EQ(source->Read().status, FrameRead::Status::kEnd);
}

TEST_F(FrameSourceTest, MissingAndNonVideoFilesSayWhy) {
  std::string error;
  EXPECT_FALSE(OpenFrameSource((dir_ / "nope.mp4").string(), &error));
  EXPECT_NE(error.find("no such file"), std::string::npos);
  std::ofstream(dir_ / "garbage.mp4") << "garbage garbage garbage";
  EXPECT_FALSE(OpenFrameSource((dir_ / "garbage.mp4").string(), &error));
  EXPECT_NE(error.find("cannot open as video"), std::string::npos);
  EXPECT_FALSE(OpenFrameSource(dir_.string(), &error));  // empty directory
}

TEST(SimSourceSpec, OpensBuiltinScenesAndExplainsUnknownOnes) {
  std::string error;
  auto source = OpenFrameSource("sim:corridor", &error);
  ASSERT_TRUE(source) << error;
  EXPECT_EQ(source->Description(), "sim:corridor");
  EXPECT_TRUE(source->CanSeek());
  EXPECT_FALSE(OpenFrameSource("sim:coridor", &error));
  EXPECT_NE(error.find("no such built-in scene"), std::string::npos) << error;
  EXPECT_NE(error.find("corridor"), std::string::npos) << error;
  EXPECT_FALSE(OpenFrameSource("sim:/nonexistent/scene.json", &error));
  EXPECT_NE(error.find("cannot open scene file"), std::string::npos) << error;
}

}  // namespace
}  // namespace lintel
