// Drawn test scenes.
#include "tests/support/test_scenes.h"

#include <opencv2/imgproc.hpp>

namespace lintel::test {

DrawnDoor DrawDoor(int x0, int x1, int top, int bottom, int lintel_dy) {
  DrawnDoor d;
  d.frame = cv::Mat(480, 640, CV_8UC3, cv::Scalar(185, 190, 195));
  const cv::Point poly[4] = {{x0, bottom}, {x0, top}, {x1, top + lintel_dy}, {x1, bottom}};
  cv::fillConvexPoly(d.frame, poly, 4, cv::Scalar(60, 70, 90), cv::LINE_8);
  cv::Mat noise(d.frame.size(), CV_8UC3);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(2));
  d.frame += noise;
  d.left_top = cv::Point2f(float(x0), float(top));
  d.left_bottom = cv::Point2f(float(x0), float(bottom));
  d.right_top = cv::Point2f(float(x1), float(top + lintel_dy));
  d.right_bottom = cv::Point2f(float(x1), float(bottom));
  return d;
}

}  // namespace lintel::test
