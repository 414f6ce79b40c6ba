// Recordings (core/record/recording.h) on disk: a whole one reads back record for record; a
// file cut at a record boundary, a flipped byte and a damaged header are each named as such.
#include "core/record/recording.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/sources/frame_source.h"
#include "tests/support/temp_dir.h"

namespace lintel::loop {
namespace {

namespace fs = std::filesystem;

class RecordingFile : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("rec");
    dir_ = tmp_->path();
    path_ = (dir_ / "s.rec").string();
    std::string error;
    auto w = RecordingWriter::Open(path_, &error);
    ASSERT_TRUE(w) << error;
    w->Header({"{}", 12.5, "sim:corridor"});
    for (int i = 0; i < 3; ++i) {
      StepInput in;
      in.now_s = 13 + i;
      in.devices.controller_ok = true;
      in.frame = CameraFrame{13.0 + i, i, cv::Mat(48, 64, CV_8UC3, cv::Scalar(i, 2 * i, 3 * i))};
      w->Step(in);
      w->Packet(13.01 + i, "controller", true, protocol::Laser(i % 2 == 1), "Laser", false);
    }
    ASSERT_TRUE(w->Close(&error)) << error;
    ASSERT_FALSE(fs::exists(path_ + ".partial"));
  }
  void TearDown() override { tmp_.reset(); }

  // Reads every record; returns how many, with the error (if any) in *error.
  int ReadAll(std::string* error, bool follow = false) {
    auto r = RecordingReader::Open(path_, error);
    if (!r) return -1;
    r->SetFollow(follow);
    int n = 0;
    while (r->Next(error)) ++n;
    return n;
  }
  void Flip(long offset) {
    std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(offset);
    const char c = char(f.get() ^ 0x10);
    f.seekp(offset);
    f.put(c);
  }
  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
  std::string path_;
};

TEST_F(RecordingFile, AWholeRecordingReadsBackRecordForRecord) {
  std::string error;
  auto r = RecordingReader::Open(path_, &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->header().source, "sim:corridor");
  EXPECT_DOUBLE_EQ(r->header().t0, 12.5);
  int steps = 0, packets = 0;
  while (auto rec = r->Next(&error)) {
    if (std::holds_alternative<StepInput>(*rec)) {
      const StepInput& in = std::get<StepInput>(*rec);
      ASSERT_TRUE(in.frame);
      EXPECT_EQ(in.frame->image.at<cv::Vec3b>(5, 5)[1], 2 * steps);
      ++steps;
    } else {
      ++packets;
    }
  }
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(steps, 3);
  EXPECT_EQ(packets, 3);
}

TEST_F(RecordingFile, CutAtARecordBoundaryIsNamedAsTruncated) {
  // The end marker is the last record: {"records":7} with its type, length and checksum.
  const std::string end_json = nlohmann::json{{"records", 7}}.dump();
  fs::resize_file(path_, fs::file_size(path_) - (1 + 4 + end_json.size() + 4));
  std::string error;
  EXPECT_EQ(ReadAll(&error), 6);
  EXPECT_NE(error.find("truncated: no end marker after record 7"), std::string::npos) << error;
  // Still being written (run mode follows it): not an error, only not there yet.
  error.clear();
  EXPECT_EQ(ReadAll(&error, /*follow=*/true), 6);
  EXPECT_TRUE(error.empty()) << error;
}

TEST_F(RecordingFile, AFlippedByteIsAChecksumMismatchAtItsRecord) {
  Flip(long(fs::file_size(path_)) - 60);  // inside the last packet record
  std::string error;
  const int n = ReadAll(&error);
  EXPECT_GE(n, 4);
  EXPECT_LT(n, 6);
  EXPECT_NE(error.find("checksum mismatch"), std::string::npos) << error;
  EXPECT_NE(error.find("s.rec: record "), std::string::npos) << error;
}

TEST_F(RecordingFile, ADamagedHeaderIsDamageNotAMissingFile) {
  Flip(20);  // inside the header's JSON
  std::string error;
  bool damaged = false;
  EXPECT_FALSE(RecordingReader::Open(path_, &error, &damaged));
  EXPECT_TRUE(damaged);
  EXPECT_NE(error.find("checksum mismatch"), std::string::npos) << error;
  EXPECT_FALSE(RecordingReader::Open((dir_ / "none.rec").string(), &error, &damaged));
  EXPECT_FALSE(damaged);
}

// The bench and eval open a recording as a frame source: every camera frame, seekable, exact.
TEST_F(RecordingFile, IsAFrameSourceSteppedAndSeekedExactly) {
  std::string error;
  auto source = OpenFrameSource(path_, &error);
  ASSERT_TRUE(source) << error;
  EXPECT_EQ(source->FrameCount(), 3);
  EXPECT_TRUE(source->CanSeek());
  for (int i = 0; i < 3; ++i) {
    const FrameRead r = source->Read();
    ASSERT_EQ(r.status, FrameRead::Status::kFrame) << r.error;
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.image.at<cv::Vec3b>(5, 5)[1], 2 * i);
  }
  EXPECT_EQ(source->Read().status, FrameRead::Status::kEnd);
  ASSERT_TRUE(source->Seek(1));
  const FrameRead again = source->Read();
  EXPECT_EQ(again.index, 1);
  EXPECT_EQ(again.image.at<cv::Vec3b>(5, 5)[2], 3);
  EXPECT_DOUBLE_EQ(again.timestamp_ms, 14000);
}

TEST_F(RecordingFile, ACutRecordingGivesItsFramesThenSaysWhy) {
  fs::resize_file(path_, fs::file_size(path_) - 60);  // into the last packet record
  std::string error;
  auto source = OpenFrameSource(path_, &error);
  ASSERT_TRUE(source) << error;
  EXPECT_EQ(source->FrameCount(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(source->Read().status, FrameRead::Status::kFrame);
  const FrameRead end = source->Read();
  EXPECT_EQ(end.status, FrameRead::Status::kError);
  EXPECT_NE(end.error.find("truncated"), std::string::npos) << end.error;
  std::ofstream(dir_ / "junk.rec") << "not a recording";
  EXPECT_FALSE(OpenFrameSource((dir_ / "junk.rec").string(), &error));
  EXPECT_NE(error.find("not a lintel recording"), std::string::npos) << error;
}

}  // namespace
}  // namespace lintel::loop
