// Reading one image file from outside: a header that claims more than kMaxImagePixels (or a
// decoder that refuses) is an error for that file, never an exception that ends the run.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace lintel {

// 40 megapixels: far beyond any camera frame or labelled photo this tool works on, and a
// decoded BGR image of that size is 120 MB.
inline constexpr double kMaxImagePixels = 40e6;

// Width and height from a PNG, JPEG or BMP header without decoding; nullopt for other formats
// or a header that cannot be read.
std::optional<cv::Size> ImageHeaderSize(const std::string& path);

// The image as BGR, or empty with *error ("PATH: ...") when it cannot be read, does not decode,
// or is larger than kMaxImagePixels.
cv::Mat ReadImageFile(const std::string& path, std::string* error);

}  // namespace lintel
