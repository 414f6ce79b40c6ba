// Flat-shaded pinhole rendering of a corridor with doorways on both walls.
#include "core/demo_corridor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lintel {
namespace {

constexpr double kFocalPx = 554.3;  // 320 / tan(30 deg): 60 degree horizontal field of view
constexpr double kCx = 320, kCy = 240;
constexpr double kCameraHeightM = 1.1;
constexpr double kHalfWidthM = 1.1;  // corridor half width
constexpr double kCeilingM = 2.6;
constexpr double kEndZ = 26.0;   // end wall, metres from the start
constexpr double kStepM = 0.06;  // per frame
constexpr double kNearM = 0.25;

struct Door {
  double side;    // -1 left wall, +1 right wall
  double z0;      // near edge along the corridor, m
  double width;   // m
  double height;  // m
  cv::Scalar leaf;
};

const std::array<Door, 7> kDoors = {{
    {-1, 3.5, 0.9, 2.05, {60, 90, 140}},
    {+1, 5.5, 0.9, 2.05, {50, 70, 110}},
    {-1, 9.0, 0.9, 2.05, {70, 100, 150}},
    {+1, 11.5, 1.0, 2.10, {40, 40, 45}},
    {-1, 14.5, 0.9, 2.05, {60, 90, 140}},
    {+1, 17.0, 0.9, 2.05, {55, 80, 120}},
    {-1, 20.5, 0.9, 2.05, {65, 95, 145}},
}};

cv::Point2f Project(double x, double y, double z_rel) {
  return {static_cast<float>(kCx + kFocalPx * x / z_rel),
          static_cast<float>(kCy - kFocalPx * (y - kCameraHeightM) / z_rel)};
}

void FillQuad(cv::Mat& img, const std::array<cv::Point2f, 4>& q, const cv::Scalar& color) {
  std::array<cv::Point, 4> pts;
  constexpr int kShift = 4;  // sub-pixel vertices
  for (size_t i = 0; i < 4; ++i) {
    pts[i] = cv::Point(cvRound(q[i].x * (1 << kShift)), cvRound(q[i].y * (1 << kShift)));
  }
  cv::fillConvexPoly(img, pts.data(), 4, color, cv::LINE_AA, kShift);
}

// A rectangle on a side wall between depths z0..z1 (relative) and heights y0..y1.
std::array<cv::Point2f, 4> WallRect(double side, double z0, double z1, double y0, double y1,
                                    double inset = 0) {
  const double x = side * (kHalfWidthM - inset);
  return {Project(x, y0, z0), Project(x, y1, z0), Project(x, y1, z1), Project(x, y0, z1)};
}

}  // namespace

cv::Mat DemoCorridor::Render(int frame) const {
  const double cam_z = frame * kStepM;
  const double far = kEndZ - cam_z;
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(170, 180, 185));
  // Ceiling, floor and walls as quads from the near plane to the end wall.
  const double n = kNearM;
  FillQuad(img,
           {Project(-kHalfWidthM, kCeilingM, n), Project(kHalfWidthM, kCeilingM, n),
            Project(kHalfWidthM, kCeilingM, far), Project(-kHalfWidthM, kCeilingM, far)},
           {215, 220, 222});
  FillQuad(img,
           {Project(-kHalfWidthM, 0, n), Project(kHalfWidthM, 0, n), Project(kHalfWidthM, 0, far),
            Project(-kHalfWidthM, 0, far)},
           {95, 105, 115});
  for (const double side : {-1.0, 1.0}) {
    FillQuad(img, WallRect(side, n, far, 0, kCeilingM), {175, 190, 198});
    FillQuad(img, WallRect(side, n, far, 0, 0.1), {70, 75, 80});  // skirting board
  }
  FillQuad(img,
           {Project(-kHalfWidthM, 0, far), Project(-kHalfWidthM, kCeilingM, far),
            Project(kHalfWidthM, kCeilingM, far), Project(kHalfWidthM, 0, far)},
           {160, 170, 180});
  // Doors, far to near so nearer ones overdraw.
  for (auto it = kDoors.rbegin(); it != kDoors.rend(); ++it) {
    const Door& d = *it;
    const double z0 = d.z0 - cam_z, z1 = z0 + d.width;
    if (z0 < kNearM + 0.1) continue;
    const double casing = 0.07;
    FillQuad(img, WallRect(d.side, z0 - casing, z1 + casing, 0, d.height + casing, 0.001),
             {230, 235, 238});
    FillQuad(img, WallRect(d.side, z0, z1, 0, d.height, 0.002), d.leaf);
  }
  // Mild sensor noise so edges are not perfectly clean (deterministic per frame).
  cv::Mat noise(img.size(), CV_16SC3);
  cv::RNG rng(static_cast<uint64_t>(frame) * 7919u + 17u);
  rng.fill(noise, cv::RNG::NORMAL, 0, 3);
  cv::Mat img16;
  img.convertTo(img16, CV_16SC3);
  img16 += noise;
  img16.convertTo(img, CV_8UC3);
  return img;
}

std::vector<cv::Rect2f> DemoCorridor::DoorBoxes(int frame) const {
  const double cam_z = frame * kStepM;
  std::vector<cv::Rect2f> boxes;
  const cv::Rect2f image(0, 0, 640, 480);
  for (const Door& d : kDoors) {
    const double z0 = d.z0 - cam_z, z1 = z0 + d.width;
    if (z0 < kNearM + 0.1) continue;
    const auto q = WallRect(d.side, z0, z1, 0, d.height);
    float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
    for (const auto& p : q) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
    const cv::Rect2f box = cv::Rect2f(x0, y0, x1 - x0, y1 - y0) & image;
    if (box.area() > 0) boxes.push_back(box);
  }
  return boxes;
}

}  // namespace lintel
