// Bringing an image of any size to what the 640x480 camera would deliver.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace lintel {

enum class FrameFit {
  kStretch,  // resize to exactly 640x480 (aspect ratio not kept)
  kFit,      // scale to fit inside 640x480, aspect ratio kept, no padding
  kNative,   // leave the image as it is
};
std::optional<FrameFit> FrameFitFromString(const std::string& name);
const char* ToString(FrameFit fit);

struct CameraFrame {
  cv::Mat image;
  double to_source_x = 1.0;  // multiply frame x by this for source-image x
  double to_source_y = 1.0;
};
CameraFrame ToCameraFrame(const cv::Mat& source, FrameFit fit);

}  // namespace lintel
