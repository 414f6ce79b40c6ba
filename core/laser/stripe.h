// Finding the laser stripe in every image column: the red difference between a laser-on
// and a laser-off frame (same exposure), R - max(G, B) so that white light does not count, a
// sub-pixel peak from a 3-point Gaussian fit (parabolic where the Gaussian cannot be taken),
// and rejection of clipped peaks, of columns with two comparable peaks (reflections) and of
// isolated rows that do not continue into a neighbouring column.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/params/params.h"

namespace lintel {

enum class StripeStatus : uint8_t { kFound, kNone, kSaturated, kAmbiguous, kIsolated };
const char* ToString(StripeStatus s);

struct StripeProfile {
  std::vector<float> row;         // sub-pixel row per column, NaN unless kFound
  std::vector<float> confidence;  // 0-1
  std::vector<StripeStatus> status;
  std::vector<float> peak;  // background-free redness at the peak (8-bit)
  int found() const;
};

// `off` may be empty: the stripe is then found from `on` alone, with lower confidence.
StripeProfile ExtractStripe(const cv::Mat& on, const cv::Mat& off, const StripeParams& params);

}  // namespace lintel
