// Resizing inputs to camera resolution, remembering the factors to map results back.
#include "core/sources/camera_frame.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace lintel {

std::optional<FrameFit> FrameFitFromString(const std::string& name) {
  if (name == "stretch") return FrameFit::kStretch;
  if (name == "fit") return FrameFit::kFit;
  if (name == "native") return FrameFit::kNative;
  return std::nullopt;
}

const char* ToString(FrameFit fit) {
  return fit == FrameFit::kStretch ? "stretch" : fit == FrameFit::kFit ? "fit" : "native";
}

CameraFrame ToCameraFrame(const cv::Mat& source, FrameFit fit) {
  constexpr int kW = 640, kH = 480;
  CameraFrame out;
  cv::Size size = source.size();
  if (fit == FrameFit::kStretch) {
    size = {kW, kH};
  } else if (fit == FrameFit::kFit) {
    const double k = std::min(double(kW) / source.cols, double(kH) / source.rows);
    size = {std::max(2, cvRound(source.cols * k)), std::max(2, cvRound(source.rows * k))};
  }
  if (size == source.size()) {
    out.image = source;
  } else {
    cv::resize(source, out.image, size, 0, 0, cv::INTER_AREA);
  }
  out.to_source_x = double(source.cols) / out.image.cols;
  out.to_source_y = double(source.rows) / out.image.rows;
  return out;
}

}  // namespace lintel
