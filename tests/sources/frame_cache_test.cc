// Exact random access over real videos (OpenCV's FFmpeg backend) with a cache too small to
// hold them, so that stepping back must seek: every frame equals the sequentially decoded one.
#include "core/sources/frame_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <random>

#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

// A video whose frames all differ: a moving bar and the index as a bar code.
std::string WriteVideo(const fs::path& path, int fourcc, int frames) {
  cv::VideoWriter w(path.string(), cv::CAP_FFMPEG, fourcc, 15, cv::Size(320, 240));
  if (!w.isOpened()) return "";
  for (int i = 0; i < frames; ++i) {
    cv::Mat f(240, 320, CV_8UC3, cv::Scalar(90, 100, 110));
    cv::rectangle(f, cv::Rect(10 + 2 * i, 60, 30, 150), cv::Scalar(30, 30, 30), cv::FILLED);
    for (int b = 0; b < 8; ++b)
      cv::rectangle(f, cv::Rect(10 + b * 24, 10, 20, 20), cv::Scalar::all((i >> b) & 1 ? 250 : 5),
                    cv::FILLED);
    w.write(f);
  }
  return path.string();
}

class FrameCacheVideo : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(FrameCacheVideo, SteppingAnywhereGivesTheSequentialFrames) {
  const auto [ext, fourcc] = GetParam();
  const test::TempDir tmp("cache");
  const fs::path& dir = tmp.path();
  const std::string path = WriteVideo(dir / (std::string("v.") + ext), fourcc, 120);
  if (path.empty()) GTEST_SKIP() << "this OpenCV cannot write " << ext;
  std::vector<cv::Mat> reference;
  cv::VideoCapture cap(path, cv::CAP_FFMPEG);
  for (cv::Mat f; cap.read(f);) reference.push_back(f.clone());
  ASSERT_EQ(reference.size(), 120u);
  std::string error;
  auto cache = FrameCache::Open(path, {}, &error, 6);  // far smaller than the video
  ASSERT_TRUE(cache) << error;
  for (int i = 0; i < 120; ++i)
    ASSERT_EQ(cv::norm(cache->Get(i).image, reference[size_t(i)], cv::NORM_INF), 0) << i;
  std::mt19937 rng(5);
  for (int k = 0; k < 60; ++k) {
    const int i = int(rng() % 120);
    const FrameRead r = cache->Get(i);
    ASSERT_EQ(r.status, FrameRead::Status::kFrame) << i;
    ASSERT_EQ(cv::norm(r.image, reference[size_t(i)], cv::NORM_INF), 0)
        << "frame " << i << " after " << k << " jumps";
  }
  EXPECT_GT(cache->timestamp_seeks(), 10);  // the seek path really ran
  std::printf("%s: %d decoded, %d timestamp seeks, %d restarts\n", ext, cache->decoded_frames(),
              cache->timestamp_seeks(), cache->restarts());
}

INSTANTIATE_TEST_SUITE_P(
    Codecs, FrameCacheVideo,
    ::testing::Values(std::make_pair("avi", cv::VideoWriter::fourcc('X', 'V', 'I', 'D')),
                      std::make_pair("mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v')),
                      std::make_pair("mkv", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'))));

}  // namespace
}  // namespace lintel
