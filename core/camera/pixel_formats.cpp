#include "core/camera/pixel_formats.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace lintel::camera {

std::string FourCCText(uint32_t fourcc) {
  std::string s(4, '?');
  for (int i = 0; i < 4; ++i) {
    const char c = char((fourcc >> (8 * i)) & 0xff);
    if (c >= 32 && c < 127) s[size_t(i)] = c;
  }
  return s;
}

cv::Mat DecodeYuyv(std::span<const uint8_t> bytes, int width, int height, int stride,
                   std::string* error) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || stride < 2 * width) {
    *error = "YUYV: bad geometry " + std::to_string(width) + "x" + std::to_string(height) +
             " stride " + std::to_string(stride);
    return {};
  }
  const size_t need = size_t(stride) * size_t(height - 1) + size_t(2 * width);
  if (bytes.size() < need) {
    *error = "YUYV: frame holds " + std::to_string(bytes.size()) + " bytes, " +
             std::to_string(width) + "x" + std::to_string(height) + " needs " +
             std::to_string(need);
    return {};
  }
  // The Mat header only wraps the driver's buffer; cvtColor copies out of it.
  const cv::Mat yuyv(height, width, CV_8UC2, const_cast<uint8_t*>(bytes.data()), size_t(stride));
  cv::Mat bgr;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  return bgr;
}

cv::Mat DecodeMjpeg(std::span<const uint8_t> bytes, std::string* error) {
  // A JPEG starts with SOI (FF D8); imdecode would also accept other formats, which a
  // camera claiming MJPEG never sends, so refuse them here.
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) {
    *error = "MJPEG: frame of " + std::to_string(bytes.size()) + " bytes has no JPEG header";
    return {};
  }
  const cv::Mat raw(1, int(bytes.size()), CV_8UC1, const_cast<uint8_t*>(bytes.data()));
  cv::Mat bgr = cv::imdecode(raw, cv::IMREAD_COLOR);
  if (bgr.empty())
    *error = "MJPEG: frame of " + std::to_string(bytes.size()) + " bytes does not decode";
  return bgr;
}

}  // namespace lintel::camera
