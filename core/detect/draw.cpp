// Composite drawing in the thesis's layout (its Figure 5.1).
#include "core/detect/draw.h"

#include <array>
#include <opencv2/imgproc.hpp>

namespace lintel {
namespace {

const std::array<cv::Scalar, 6> kPalette = {
    {{0, 0, 255}, {0, 255, 0}, {255, 128, 0}, {0, 255, 255}, {0, 128, 255}, {255, 0, 255}}};

cv::Point2f Scale(cv::Point2f p, double k) { return p * static_cast<float>(k); }

}  // namespace

cv::Mat DrawLines(const FrameResult& r) {
  cv::Mat grey = r.vertical_edges.clone();
  if (!r.horizontal_edges.empty()) cv::max(grey, r.horizontal_edges, grey);
  cv::Mat out;
  cv::cvtColor(grey / 2, out, cv::COLOR_GRAY2BGR);
  size_t c = 0;
  for (const Segment& s : r.merged_vertical) {
    cv::line(out, s.a, s.b, kPalette[c++ % kPalette.size()], 1, cv::LINE_AA);
  }
  for (const Segment& s : r.merged_horizontal) {
    cv::line(out, s.a, s.b, kPalette[c++ % kPalette.size()], 1, cv::LINE_AA);
  }
  return out;
}

cv::Mat DrawDoors(const cv::Mat& frame, const FrameResult& r) {
  cv::Mat out = frame.channels() == 3 ? frame.clone() : cv::Mat();
  if (out.empty()) cv::cvtColor(frame, out, cv::COLOR_GRAY2BGR);
  cv::Mat overlay = out.clone();
  const double k = r.working_to_frame;
  for (const DoorCandidate& d : r.doors) {
    const cv::Point2f lb = Scale(d.left_jamb.a, k), lt = Scale(d.left_jamb.b, k);
    const cv::Point2f rt = Scale(d.right_jamb.b, k), rb = Scale(d.right_jamb.a, k);
    const float bottom = std::max(lb.y, rb.y);  // as the thesis draws: down to the lower end
    std::array<cv::Point, 4> poly = {cv::Point(cvRound(lb.x), cvRound(bottom)), cv::Point(lt),
                                     cv::Point(rt), cv::Point(cvRound(rb.x), cvRound(bottom))};
    cv::fillConvexPoly(overlay, poly.data(), 4, cv::Scalar(0, 0, 255), cv::LINE_AA);
  }
  cv::addWeighted(overlay, 0.35, out, 0.65, 0, out);
  for (const DoorCandidate& d : r.doors) {
    for (const Segment* s : {&d.left_jamb, &d.right_jamb, &d.lintel}) {
      cv::line(out, Scale(s->a, k), Scale(s->b, k), cv::Scalar(0, 255, 255), 2, cv::LINE_AA);
    }
  }
  return out;
}

cv::Mat DrawComposite(const cv::Mat& frame, const FrameResult& r) {
  const int w = frame.cols, h = frame.rows;
  const int half_w = w / 2, half_h = h / 2;
  cv::Mat out(h, w + half_w, CV_8UC3, cv::Scalar::all(0));
  cv::Mat bgr = frame;
  if (frame.channels() == 1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  bgr.copyTo(out(cv::Rect(0, 0, w, h)));
  cv::Mat lines;
  cv::resize(DrawLines(r), lines, cv::Size(half_w, half_h), 0, 0, cv::INTER_NEAREST);
  lines.copyTo(out(cv::Rect(w, 0, half_w, half_h)));
  cv::Mat doors;
  cv::resize(DrawDoors(frame, r), doors, cv::Size(half_w, half_h), 0, 0, cv::INTER_AREA);
  doors.copyTo(out(cv::Rect(w, half_h, half_w, half_h)));
  cv::line(out, {w, 0}, {w, h}, cv::Scalar(0, 0, 255));
  cv::line(out, {w, half_h}, {w + half_w, half_h}, cv::Scalar(0, 0, 255));
  return out;
}

}  // namespace lintel
