// Frame sources behind one interface: a video file, a folder of images, one image, and the
// synthetic world (`sim:SCENE`). Read failures are values, not exceptions.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_choice.h"

namespace lintel {

struct FrameRead {
  enum class Status { kFrame, kEnd, kError };
  Status status = Status::kEnd;
  cv::Mat image;             // 8-bit BGR
  int index = 0;             // frame number in the source, from 0
  std::string name;          // image file name, or "" for video frames
  std::string error;         // kError: what went wrong, naming file and frame
  double timestamp_ms = -1;  // video: the frame's presentation time (-1 unknown)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::string Description() const = 0;  // path or "sim:corridor"
  virtual FrameRead Read() = 0;
  virtual int FrameCount() const { return -1; }  // -1: unknown
  // Random access: the next Read() returns frame `index` exactly.
  virtual bool CanSeek() const { return false; }
  virtual bool Seek(int /*index*/) { return false; }
  // Video: repositions near a presentation time; the next Read() tells by its timestamp
  // which frame it landed on (the index it reports is not trusted after this).
  virtual bool SeekTime(double /*ms*/) { return false; }
  // kError reads after which the source cannot continue (video) vs. can (image folder).
  virtual bool CanContinueAfterError() const { return false; }
  // True when a frame's image depends on more than its index (a sim: scene taking pan/tilt
  // and laser from the simulated devices): such frames are rendered anew on every read, never
  // served from a cache made at another pose.
  virtual bool FramesDependOnDevices() const { return false; }
};

// How the synthetic world's laser behaves when no device simulator drives it.
enum class SimLaser { kOff, kOn, kAlternate /* on for odd frames */ };

struct SourceOptions {
  unsigned sim_seed = 0;  // 0: the scene's own seed
  double sim_speed = 0;   // m/s; 0: the scene's path speed
  SimLaser sim_laser = SimLaser::kOff;
  std::string sim_link;         // directory of a running device simulator's link ("" = none)
  camera::CameraChoice camera;  // format, rate, exposure lock and controls for v4l2: sources
  std::vector<std::string>* camera_messages = nullptr;  // where v4l2: says what it adjusted
};

// Opens `spec`: a video file, an image file, a directory of images, a loop recording (.rec),
// "sim:SCENE" (a built-in scene name or a scene file), or a camera: "v4l2:/dev/video0" or
// "/dev/video0". On failure returns nullptr with *error set.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& spec, std::string* error,
                                             const SourceOptions& options = {});

// Image files in a directory, sorted by name (jpg, jpeg, png, bmp, tif, tiff; any case).
std::vector<std::string> ListImages(const std::string& dir);

std::unique_ptr<FrameSource> OpenV4l2Source(const std::string& path, const SourceOptions& options,
                                            std::string* error);

}  // namespace lintel
