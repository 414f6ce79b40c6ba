// Conversions from the camera's wire formats to the 8-bit BGR the detector takes. Pure
// functions over bytes, so they are tested without a camera.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>

namespace lintel::camera {

constexpr uint32_t FourCC(char a, char b, char c, char d) {
  return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 |
         uint32_t(uint8_t(d)) << 24;
}
constexpr uint32_t kYuyv = FourCC('Y', 'U', 'Y', 'V');
constexpr uint32_t kMjpeg = FourCC('M', 'J', 'P', 'G');

std::string FourCCText(uint32_t fourcc);  // "YUYV"; unprintable bytes as '?'

// YUYV 4:2:2 (bytes Y0 U Y1 V) of width x height with `stride` bytes per row. Returns an
// empty Mat and sets *error when the buffer is shorter than the image needs.
cv::Mat DecodeYuyv(std::span<const uint8_t> bytes, int width, int height, int stride,
                   std::string* error);
// One Motion-JPEG frame. A truncated or corrupt frame gives an empty Mat and *error.
cv::Mat DecodeMjpeg(std::span<const uint8_t> bytes, std::string* error);

}  // namespace lintel::camera
