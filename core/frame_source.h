// Frame sources behind one interface: a video file, a folder of images, one image, and the
// generated demo corridor. Read failures are values, not exceptions.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lintel {

struct FrameRead {
  enum class Status { kFrame, kEnd, kError };
  Status status = Status::kEnd;
  cv::Mat image;      // 8-bit BGR
  int index = 0;      // frame number in the source, from 0
  std::string name;   // image file name, or "" for video frames
  std::string error;  // kError: what went wrong, naming file and frame
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::string Description() const = 0;  // path or "demo:corridor"
  virtual FrameRead Read() = 0;
  virtual int FrameCount() const { return -1; }  // -1: unknown
  // kError reads after which the source cannot continue (video) vs. can (image folder).
  virtual bool CanContinueAfterError() const { return false; }
};

// Opens `spec`: a video file, an image file, a directory of images, or "demo:corridor".
// nullopt-like failure is reported through *error with the reason.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& spec, std::string* error);

// Image files in a directory, sorted by name (jpg, jpeg, png, bmp, tif, tiff; any case).
std::vector<std::string> ListImages(const std::string& dir);

}  // namespace lintel
