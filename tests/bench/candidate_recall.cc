// Where each building's doors are lost, stage by stage: for every near, fully visible door of
// a suite, is there a merged vertical segment at each of its sides (the jambs), a jamb pair
// whose box matches it, a candidate before suppression, and a final detection?
//   lintel_bench_candidate_recall SUITE.json [--draw DIR]
// With --draw, each item with a missed door is written to DIR as a picture of the working
// image: merged verticals (yellow), merged horizontals (cyan), the missed doors (red), the
// found ones (green) and the detections (magenta), to see which evidence is there.
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/coverage_match.h"
#include "core/detect/pipeline.h"
#include "core/metrics/suite.h"

namespace lintel {
namespace {

struct Counts {
  int doors = 0, left = 0, right = 0, both = 0, pair = 0, final = 0;
  long verticals = 0, pairs = 0, items = 0;
};

cv::Rect2f Working(const cv::Rect2f& source, const LabelledItem& item, double working_to_frame) {
  const double kx = working_to_frame * item.scale.x, ky = working_to_frame * item.scale.y;
  return {float(source.x / kx), float(source.y / ky), float(source.width / kx),
          float(source.height / ky)};
}

void Draw(const std::string& dir, const std::string& name, const FrameResult& r,
          const std::vector<std::pair<cv::Rect2f, bool>>& doors) {
  cv::Mat out;
  cv::cvtColor(r.working, out, cv::COLOR_GRAY2BGR);
  cv::resize(out, out, {}, 2, 2, cv::INTER_NEAREST);
  auto p = [](cv::Point2f q) { return cv::Point(cvRound(2 * q.x), cvRound(2 * q.y)); };
  auto rect = [](const cv::Rect2f& b) {
    return cv::Rect(cvRound(2 * b.x), cvRound(2 * b.y), cvRound(2 * b.width),
                    cvRound(2 * b.height));
  };
  for (const Segment& s : r.merged_vertical) cv::line(out, p(s.a), p(s.b), {0, 255, 255}, 1);
  for (const Segment& s : r.merged_horizontal) cv::line(out, p(s.a), p(s.b), {255, 255, 0}, 1);
  for (const DoorCandidate& d : r.doors) cv::rectangle(out, rect(d.bbox), {255, 0, 255}, 1);
  for (const auto& [b, found] : doors)
    cv::rectangle(out, rect(b), found ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 255), 2);
  std::string file = name;
  for (char& ch : file)
    if (ch == '/' || ch == ' ') ch = '_';
  cv::imwrite(dir + "/" + file + ".png", out);
}

int Run(const std::string& path, const std::string& draw_dir) {
  std::string error;
  const auto suite = LoadSuite(path, &error);
  if (!suite) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  const SuiteData data = LoadSuiteData(*suite, FrameFit::kFit, {});
  for (const auto& s : data.skipped) std::printf("%s\n", s.c_str());
  const DetectorParams params;
  std::map<std::string, Counts> by;
  for (const auto& set : data.sets) {
    Counts& c = by[set.building];
    for (const LabelledItem& item : set.set.items) {
      const FrameResult r = DetectInWorking(item.working, item.frame_size, params);
      ++c.items;
      c.verticals += long(r.merged_vertical.size());
      const auto& v = r.merged_vertical;
      for (size_t i = 0; i < v.size(); ++i)
        for (size_t j = i + 1; j < v.size(); ++j) c.pairs += 1;
      const auto finals = DoorBoxesInSource(r, item.scale);
      std::vector<std::pair<cv::Rect2f, bool>> drawn;
      bool missed = false;
      for (const VideoDoorLabel& door : item.video->doors) {
        if (!door.Required()) continue;
        ++c.doors;
        const cv::Rect2f w = Working(door.box, item, r.working_to_frame);
        const float tol = std::max(3.f, 0.15f * w.width);
        bool left = false, right = false;
        for (const Segment& s : v) {
          const float x = 0.5f * (s.a.x + s.b.x);
          const float len = s.Length();
          if (len < 0.25f * w.height) continue;
          left |= std::abs(x - w.x) < tol;
          right |= std::abs(x - (w.x + w.width)) < tol;
        }
        c.left += left;
        c.right += right;
        c.both += left && right;
        bool pair = false;
        for (size_t i = 0; i < v.size() && !pair; ++i)
          for (size_t j = 0; j < v.size() && !pair; ++j) {
            if (i == j) continue;
            const Segment& l = v[i];
            const Segment& rr = v[j];
            const float x0 = std::min(l.a.x, l.b.x), x1 = std::max(rr.a.x, rr.b.x);
            if (x1 <= x0) continue;
            const float y0 = std::min(std::min(l.b.y, rr.b.y), std::min(l.a.y, rr.a.y));
            const float y1 = std::max(std::max(l.a.y, rr.a.y), std::max(l.b.y, rr.b.y));
            pair |= IoU({x0, y0, x1 - x0, y1 - y0}, w) >= 0.3f;
          }
        c.pair += pair;
        bool found = false;
        for (const cv::Rect2f& b : finals) found |= IoU(b, door.box) >= 0.3f;
        c.final += found;
        drawn.emplace_back(w, found);
        missed |= !found;
      }
      if (!draw_dir.empty() && missed) Draw(draw_dir, set.building + "_" + item.name, r, drawn);
    }
  }
  std::printf("%-14s %5s %5s %6s %6s %6s %6s %6s %9s %9s\n", "building", "items", "doors", "left",
              "right", "both", "pair", "final", "vert/img", "pairs/img");
  for (const auto& [b, c] : by)
    std::printf("%-14s %5ld %5d %6.2f %6.2f %6.2f %6.2f %6.2f %9.1f %9.1f\n", b.c_str(), c.items,
                c.doors, double(c.left) / c.doors, double(c.right) / c.doors,
                double(c.both) / c.doors, double(c.pair) / c.doors, double(c.final) / c.doors,
                double(c.verticals) / double(c.items), double(c.pairs) / double(c.items));
  return 0;
}

}  // namespace
}  // namespace lintel

int main(int argc, char** argv) {
  const bool draw = argc == 4 && std::string(argv[2]) == "--draw";
  if (argc != 2 && !draw) {
    std::fprintf(stderr, "usage: lintel_bench_candidate_recall SUITE.json [--draw DIR]\n");
    return 1;
  }
  return lintel::Run(argv[1], draw ? argv[3] : "");
}
