#include "core/laser/align.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace lintel {

cv::Mat AlignPair(const cv::Mat& on, const cv::Mat& off, bool* aligned) {
  *aligned = false;
  cv::Mat a, b;
  cv::cvtColor(on, a, cv::COLOR_BGR2GRAY);
  cv::cvtColor(off, b, cv::COLOR_BGR2GRAY);
  constexpr int kLevels = 2;  // quarter size: the motion is a few pixels, the texture enough
  for (int i = 0; i < kLevels; ++i) {
    cv::pyrDown(a, a);
    cv::pyrDown(b, b);
  }
  cv::Mat h = cv::Mat::eye(3, 3, CV_32F);
  try {
    cv::findTransformECC(
        a, b, h, cv::MOTION_HOMOGRAPHY,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-4), cv::Mat(), 1);
  } catch (const cv::Exception&) {
    return off;  // no convergence (a blank or saturated frame): the pair as it is
  }
  const float s = float(1 << kLevels);
  const cv::Mat up = (cv::Mat_<float>(3, 3) << s, 0, 0, 0, s, 0, 0, 0, 1);
  const cv::Mat down = (cv::Mat_<float>(3, 3) << 1 / s, 0, 0, 0, 1 / s, 0, 0, 0, 1);
  cv::Mat warped;
  cv::warpPerspective(off, warped, up * h * down, off.size(),
                      cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  *aligned = true;
  return warped;
}

}  // namespace lintel
