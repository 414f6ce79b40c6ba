// A laser-off frame warped onto its laser-on partner. On a moving chair the two frames of a
// pair are two camera periods apart (the laser's switching delay and a full exposure after
// it), so edges move by several pixels (forward motion, the seat's pitch wobble) and leave
// false stripes in the difference. A homography found by ECC (OpenCV) on quarter-size grey
// images, about 5 ms, brings the verification of a moving pair close to that of a still one.
#pragma once

#include <opencv2/core.hpp>

namespace lintel {

// `off` warped into `on`'s geometry; `off` itself (and *aligned false) when ECC fails.
cv::Mat AlignPair(const cv::Mat& on, const cv::Mat& off, bool* aligned);

}  // namespace lintel
