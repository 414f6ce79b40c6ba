// JSON serialisation of a FrameResult.
#include "core/detect/result_json.h"

#include <cmath>

#include "core/util/utf8.h"

namespace lintel {
namespace {

double Round2(double v) { return std::round(v * 100.0) / 100.0; }

nlohmann::json Point(cv::Point2f p, double kx, double ky) {
  return {Round2(p.x * kx), Round2(p.y * ky)};
}

nlohmann::json SegmentJson(const Segment& s, double kx, double ky) {
  return {Point(s.a, kx, ky), Point(s.b, kx, ky)};
}

}  // namespace

std::vector<cv::Rect2f> DoorBoxesInSource(const FrameResult& r, const SourceScale& scale) {
  const double kx = r.working_to_frame * scale.x, ky = r.working_to_frame * scale.y;
  std::vector<cv::Rect2f> boxes;
  for (const DoorCandidate& d : r.doors) {
    boxes.emplace_back(static_cast<float>(d.bbox.x * kx), static_cast<float>(d.bbox.y * ky),
                       static_cast<float>(d.bbox.width * kx),
                       static_cast<float>(d.bbox.height * ky));
  }
  return boxes;
}

nlohmann::json ScorePartsJson(const ScoreParts& p) {
  nlohmann::json j = {{"jamb_length", Round2(p.jamb_length)},
                      {"straightness", Round2(p.straightness)},
                      {"coverage", Round2(p.coverage)},
                      {"corners", Round2(p.corners)},
                      {"edges", Round2(p.edges)},
                      {"aspect", Round2(p.aspect)}};
  if (p.border) j["border"] = true;
  return j;
}

nlohmann::json FrameResultJson(const FrameResult& r, const std::string& source, int frame,
                               const std::string& name, const SourceScale& scale) {
  const double kx = r.working_to_frame * scale.x, ky = r.working_to_frame * scale.y;
  nlohmann::json doors = nlohmann::json::array();
  const auto boxes = DoorBoxesInSource(r, scale);
  for (size_t i = 0; i < r.doors.size(); ++i) {
    const DoorCandidate& d = r.doors[i];
    const cv::Rect2f& b = boxes[i];
    // Jambs are written top end first, as the thesis stores them bottom-first internally.
    doors.push_back(
        {{"bbox", {Round2(b.x), Round2(b.y), Round2(b.x + b.width), Round2(b.y + b.height)}},
         {"left_jamb", SegmentJson({d.left_jamb.b, d.left_jamb.a}, kx, ky)},
         {"right_jamb", SegmentJson({d.right_jamb.b, d.right_jamb.a}, kx, ky)},
         {"lintel", SegmentJson(d.lintel, kx, ky)},
         {"score", Round2(d.score)},
         {"score_parts", ScorePartsJson(d.parts)},
         {"cue", d.cue == DoorCandidate::Cue::kLeaf   ? "leaf"
                 : d.cue == DoorCandidate::Cue::kPair ? "pair"
                                                      : "lintel"}});
  }
  nlohmann::json timings = nlohmann::json::object();
  for (const StageTime& t : r.timings) timings[t.stage] = std::round(t.ms * 1000.0) / 1000.0;
  timings["total"] = std::round(r.total_ms * 1000.0) / 1000.0;
  nlohmann::json line = {{"source", Utf8Safe(source)},
                         {"frame", frame},
                         {"width", static_cast<int>(std::lround(r.frame_size.width * scale.x))},
                         {"height", static_cast<int>(std::lround(r.frame_size.height * scale.y))},
                         {"doors", doors},
                         {"timings_ms", timings}};
  if (!name.empty()) line["image"] = Utf8Safe(name);
  return line;
}

}  // namespace lintel
