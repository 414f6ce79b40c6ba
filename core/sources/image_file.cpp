// Image headers read by hand (PNG IHDR, JPEG SOFn, BMP info header) so that a lying or huge
// header is refused before OpenCV allocates for it.
#include "core/sources/image_file.h"

#include <array>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace lintel {
namespace {

uint32_t BigEndian(const uint8_t* b, int n) {
  uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = v << 8 | b[i];
  return v;
}
int32_t LittleEndian32(const uint8_t* b) {
  return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 |
                 uint32_t(b[3]) << 24);
}

std::optional<cv::Size> JpegSize(std::ifstream& in) {
  // Walk the marker segments to the first start-of-frame (SOF0-15 but DHT, JPG and DAC).
  for (int segments = 0; segments < 1000; ++segments) {
    int c = in.get();
    while (c == 0xFF) c = in.get();  // fill bytes
    if (c < 0) return std::nullopt;
    const int marker = c;
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;
    uint8_t len_b[2];
    if (!in.read(reinterpret_cast<char*>(len_b), 2)) return std::nullopt;
    const uint32_t len = BigEndian(len_b, 2);
    if (len < 2) return std::nullopt;
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      uint8_t f[5];
      if (len < 7 || !in.read(reinterpret_cast<char*>(f), 5)) return std::nullopt;
      return cv::Size(int(BigEndian(f + 3, 2)), int(BigEndian(f + 1, 2)));
    }
    if (marker == 0xDA || marker == 0xD9) return std::nullopt;  // scan data before any frame
    in.seekg(std::streamoff(len - 2), std::ios::cur);
    if (in.get() != 0xFF) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::optional<cv::Size> ImageHeaderSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<uint8_t, 26> head{};
  if (!in.read(reinterpret_cast<char*>(head.data()), 2)) return std::nullopt;
  if (head[0] == 0xFF && head[1] == 0xD8) {
    in.seekg(0);
    return JpegSize(in);
  }
  if (!in.read(reinterpret_cast<char*>(head.data() + 2), head.size() - 2)) return std::nullopt;
  static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (std::equal(kPng, kPng + 8, head.begin()) &&
      std::equal(head.begin() + 12, head.begin() + 16, "IHDR"))
    return cv::Size(int(std::min<uint32_t>(BigEndian(&head[16], 4), INT32_MAX)),
                    int(std::min<uint32_t>(BigEndian(&head[20], 4), INT32_MAX)));
  if (head[0] == 'B' && head[1] == 'M') {
    const int32_t w = LittleEndian32(&head[18]), h = LittleEndian32(&head[22]);
    return cv::Size(w == INT32_MIN ? INT32_MAX : std::abs(w),
                    h == INT32_MIN ? INT32_MAX : std::abs(h));
  }
  return std::nullopt;
}

cv::Mat ReadImageFile(const std::string& path, std::string* error) {
  if (const auto size = ImageHeaderSize(path)) {
    const double pixels = double(size->width) * double(size->height);
    if (pixels > kMaxImagePixels) {
      *error = path + ": the header says " + std::to_string(size->width) + "x" +
               std::to_string(size->height) + " pixels, over the limit of " +
               std::to_string(int(kMaxImagePixels / 1e6)) + " megapixels; not decoded";
      return {};
    }
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {  // OpenCV's own size limit, or a decoder's complaint
    *error = path + ": cannot decode image (" + e.err + ")";
    return {};
  }
  if (image.empty()) {
    *error = path + ": cannot decode image";
    return {};
  }
  if (double(image.cols) * double(image.rows) > kMaxImagePixels) {
    *error = path + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
             " pixels, over the limit of " + std::to_string(int(kMaxImagePixels / 1e6)) +
             " megapixels";
    return {};
  }
  return image;
}

}  // namespace lintel
