// Video (OpenCV FFmpeg backend), image folder, single image and synthetic sources.
#include "core/sources/frame_source.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>

#include "core/sources/image_file.h"
#include "core/sources/recording_source.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace fs = std::filesystem;
namespace {

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff";
}

class ImageListSource : public FrameSource {
 public:
  ImageListSource(std::string description, std::vector<std::string> files)
      : description_(std::move(description)), files_(std::move(files)) {}
  std::string Description() const override { return description_; }
  int FrameCount() const override { return static_cast<int>(files_.size()); }
  bool CanContinueAfterError() const override { return true; }
  bool CanSeek() const override { return true; }
  bool Seek(int index) override {
    if (index < 0 || index >= static_cast<int>(files_.size())) return false;
    next_ = static_cast<size_t>(index);
    return true;
  }
  FrameRead Read() override {
    FrameRead r;
    if (next_ >= files_.size()) return r;
    r.index = static_cast<int>(next_);
    const std::string& file = files_[next_++];
    r.name = fs::path(file).filename().string();
    std::string error;
    r.image = ReadImageFile(file, &error);
    if (r.image.empty()) {
      r.status = FrameRead::Status::kError;
      r.error = file + ": frame " + std::to_string(r.index) +
                error.substr(std::min(error.size(), file.size()));
      return r;
    }
    r.status = FrameRead::Status::kFrame;
    return r;
  }

 private:
  std::string description_;
  std::vector<std::string> files_;
  size_t next_ = 0;
};

class VideoSource : public FrameSource {
 public:
  VideoSource(std::string path, const cv::VideoCapture& capture)
      : path_(std::move(path)), capture_(capture) {
    const double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    frame_count_ = n > 0 ? static_cast<int>(n) : -1;
  }
  std::string Description() const override { return path_; }
  int FrameCount() const override { return frame_count_; }
  FrameRead Read() override {
    FrameRead r;
    r.index = next_;
    if (ended_) return r;
    if (!capture_.read(r.image) || r.image.empty()) {
      ended_ = true;
      // The container's frame count tells a clean end from a truncated or corrupt stream.
      if (frame_count_ > 0 && next_ < frame_count_ - 1) {
        r.status = FrameRead::Status::kError;
        r.error = path_ + ": frame " + std::to_string(next_) +
                  ": cannot decode (file truncated or "
                  "corrupt; container says " +
                  std::to_string(frame_count_) + " frames)";
      }
      return r;
    }
    r.status = FrameRead::Status::kFrame;
    r.timestamp_ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    ++next_;
    return r;
  }
  bool SeekTime(double ms) override {
    if (!capture_.set(cv::CAP_PROP_POS_MSEC, ms)) return false;
    ended_ = false;
    return true;
  }

 private:
  std::string path_;
  cv::VideoCapture capture_;
  int frame_count_ = -1;
  int next_ = 0;
  bool ended_ = false;
};

}  // namespace

std::vector<std::string> ListImages(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && IsImageFile(entry.path()))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& spec, std::string* error,
                                             const SourceOptions& options) {
  if (spec.rfind("sim:", 0) == 0) return OpenSimSource(spec, options, error);
  if (spec.rfind("v4l2:", 0) == 0) return OpenV4l2Source(spec.substr(5), options, error);
  if (spec.rfind("/dev/video", 0) == 0) return OpenV4l2Source(spec, options, error);
  std::error_code ec;
  if (!fs::exists(spec, ec)) {
    *error = spec + ": no such file or directory";
    return nullptr;
  }
  if (fs::is_directory(spec, ec)) {
    auto files = ListImages(spec);
    if (files.empty()) {
      *error = spec + ": directory holds no images (jpg, jpeg, png, bmp, tif)";
      return nullptr;
    }
    return std::make_unique<ImageListSource>(spec, std::move(files));
  }
  if (IsImageFile(spec)) return std::make_unique<ImageListSource>(spec, std::vector{spec});
  if (fs::path(spec).extension() == ".rec") return OpenRecordingSource(spec, error);
  cv::VideoCapture capture;
  if (!capture.open(spec, cv::CAP_FFMPEG) || !capture.isOpened()) {
    *error = spec + ": cannot open as video (OpenCV FFmpeg backend) or image";
    return nullptr;
  }
  return std::make_unique<VideoSource>(spec, std::move(capture));
}

}  // namespace lintel
