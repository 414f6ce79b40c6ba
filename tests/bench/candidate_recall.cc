// Where each building's doors are lost, stage by stage: for every near, fully visible door of
// a suite, is there a merged vertical segment at each of its sides (the jambs), a jamb pair
// whose box matches it, a candidate before suppression, and a final detection?
//   lintel_bench_candidate_recall SUITE.json [--draw DIR]
// With --draw, each item with a missed door is written to DIR as a picture of the working
// image: merged verticals (yellow), merged horizontals (cyan), the missed doors (red), the
// found ones (green) and the detections (magenta), to see which evidence is there.
// Last, each building's doors measured as the leaf cue measures a jamb pair, on the label's
// own box (jambs at its sides): the leaf's contrast with the brighter wall and whether it is no
// brighter than either wall, found and missed doors apart, against the same for every pair of
// merged verticals the leaf cue's geometry admits that overlaps no such door (what a contrast
// gate must tell doors from; they may hold far or partly visible doors, scored neither way);
// and, for items whose colour image can be read (photos and stills), the leaf's distance in
// Lab's (a, b) to the nearer and to the farther wall, the colour cue a door might add; and
// each missed door by the first leaf-cue gate the segments nearest its sides fail.
#include <algorithm>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "core/detect/box_sum.h"
#include "core/detect/coverage_match.h"
#include "core/detect/leaf_match.h"
#include "core/detect/pipeline.h"
#include "core/eval/stills_labels.h"
#include "core/metrics/suite.h"
#include "core/sources/camera_frame.h"

namespace lintel {
namespace {

struct Counts {
  int doors = 0, left = 0, right = 0, both = 0, pair = 0, final = 0;
  long verticals = 0, pairs = 0, items = 0;
  // Leaf contrast (-1 when no wall is in the image) of found and missed doors, and of the
  // admissible jamb pairs that match no door; with "no brighter than either wall".
  std::vector<std::pair<double, bool>> found_leaf, missed_leaf, other_leaf;
  // The same boxes' chroma: the distance in Lab's (a, b) from the leaf to the nearer and to the
  // farther wall (8-bit Lab units), for items whose colour image can be read.
  std::vector<std::pair<double, bool>> found_near, missed_near, other_near;
  std::vector<std::pair<double, bool>> found_far, missed_far, other_far;
  // The floor line: mean |d grey / dy| on the box's bottom row (+-1 row) across its width,
  // over the same inside the box (a door's bottom meets the floor; a poster's does not).
  std::vector<std::pair<double, bool>> found_floor, missed_floor, other_floor;
  std::map<std::string, int> missed_gate;  // missed doors by the first leaf gate their pair fails
};

// Integral images of Lab's a and b channels at the working image's size.
struct Chroma {
  cv::Mat a, b;  // CV_64F integrals
  bool ok() const { return !a.empty(); }
};

// Mean |dI/dy| over the bottom band of the box, over the mean inside it; -1 out of the image.
double FloorEdge(const cv::Mat& dy_integral, double x0, double x1, double y0, double y1) {
  if (y1 + 2 > dy_integral.rows - 1) return -1;
  const BoxSum band = SumOver(dy_integral, x0, y1 - 1.5, x1, y1 + 1.5);
  const BoxSum inside = SumOver(dy_integral, x0, y0, x1, y1 - 2);
  if (band.area <= 0 || inside.area <= 0) return -1;
  return band.Mean() / std::max(1.0, inside.Mean());
}

// The leaf's distances in Lab's (a, b) to the nearer and to the farther wall beside the pair,
// leaf and walls sampled as the leaf cue samples grey (MeasureLeaf on each channel); -1 when
// no wall is in the image.
std::pair<double, double> ChromaDistance(const Chroma& c, const Segment& l, const Segment& r) {
  const double strip = LeafOptions{}.wall_strip;
  const LeafLevels a = MeasureLeaf(c.a, l, r, strip), b = MeasureLeaf(c.b, l, r, strip);
  std::vector<double> d;
  if (a.left_wall >= 0) d.push_back(std::hypot(a.leaf - a.left_wall, b.leaf - b.left_wall));
  if (a.right_wall >= 0) d.push_back(std::hypot(a.leaf - a.right_wall, b.leaf - b.right_wall));
  if (d.empty()) return {-1, -1};
  std::sort(d.begin(), d.end());
  return {d.front(), d.back()};
}

Chroma ChromaOf(const LabelledItem& item, const std::map<std::string, StillLabels>& stills) {
  if (item.path.empty()) return {};
  cv::Mat image = cv::imread(item.path, cv::IMREAD_COLOR);
  if (image.empty()) return {};
  const std::string name = item.path.substr(item.path.find_last_of('/') + 1);
  if (auto it = stills.find(name); it != stills.end()) image = UprightStill(image, it->second);
  const CameraFrame frame = ToCameraFrame(image, FrameFit::kFit);
  if (frame.image.size() != item.frame_size || frame.image.channels() != 3) return {};
  cv::Mat half, lab;
  cv::pyrDown(frame.image, half);
  if (half.size() != item.working.size()) return {};
  cv::cvtColor(half, lab, cv::COLOR_BGR2Lab);
  cv::Mat ch[3];
  cv::split(lab, ch);
  Chroma c;
  cv::integral(ch[1], c.a, CV_64F);
  cv::integral(ch[2], c.b, CV_64F);
  return c;
}

// Quantiles (10, 25, 50, 75, 90%) of the contrasts, and the share no brighter than either wall.
std::string Describe(std::vector<std::pair<double, bool>> v, const char* what = "contrast",
                     bool share = true) {
  if (v.empty()) return "none";
  std::sort(v.begin(), v.end());
  int darker = 0;
  for (const auto& [c, d] : v) darker += d;
  char buf[160];
  auto q = [&](double f) { return v[size_t(f * double(v.size() - 1))].first; };
  std::snprintf(buf, sizeof buf, "n %4zu  %s %5.2f %5.2f %5.2f %5.2f %5.2f", v.size(), what, q(0.1),
                q(0.25), q(0.5), q(0.75), q(0.9));
  std::string out = buf;
  if (share) {
    std::snprintf(buf, sizeof buf, "  not brighter %.2f", double(darker) / double(v.size()));
    out += buf;
  }
  return out;
}

// A label box's jambs: its sides over its height (a = bottom).
std::pair<Segment, Segment> JambsOfBox(const cv::Rect2f& w) {
  return {Segment{{w.x, w.y + w.height}, {w.x, w.y}},
          Segment{{w.x + w.width, w.y + w.height}, {w.x + w.width, w.y}}};
}

// The merged vertical nearest `x` within `tol` and at least `min_length` long; null if none.
const Segment* Nearest(const Segments& v, float x, float tol, float min_length) {
  const Segment* best = nullptr;
  float best_d = tol;
  for (const Segment& s : v) {
    const float d = std::abs(0.5f * (s.a.x + s.b.x) - x);
    if (s.Length() >= min_length && d < best_d) best_d = d, best = &s;
  }
  return best;
}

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
    std::map<std::string, StillLabels> stills;
    if (set.set.kind == LabelledSet::Kind::kStills) {
      std::string why;
      if (auto all = LoadStillsLabels(set.set.labels_dir, &why))
        for (const StillLabels& st : *all)
          stills[st.image.substr(st.image.find_last_of('/') + 1)] = st;
    }
    for (const LabelledItem& item : set.set.items) {
      const FrameResult r = DetectInWorking(item.working, item.frame_size, params);
      const Chroma chroma = ChromaOf(item, stills);
      cv::Mat integral, dy, dy_integral;
      cv::integral(r.working, integral, CV_64F);
      cv::Sobel(r.working, dy, CV_32F, 0, 1);
      cv::integral(cv::abs(dy), dy_integral, CV_64F);
      std::vector<cv::Rect2f> door_boxes;
      const LeafOptions leaf = LeafOptionsFor(params, r.working.rows);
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
        const Segment* left = Nearest(v, w.x, tol, 0.25f * w.height);
        const Segment* right = Nearest(v, w.x + w.width, tol, 0.25f * w.height);
        c.left += left != nullptr;
        c.right += right != nullptr;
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
        // The first leaf-cue gate the door's nearest jamb pair fails ("no pair": no segment at
        // one of its sides); "passes" when it passes them all (lost later, to suppression).
        if (!found)
          ++c.missed_gate[left && right && left != right
                              ? ToString(JudgeLeaf(integral, *left, *right, leaf))
                              : "no pair"];
        const auto [box_left, box_right] = JambsOfBox(w);
        const LeafLevels levels = MeasureLeaf(integral, box_left, box_right, leaf.wall_strip);
        (found ? c.found_leaf : c.missed_leaf)
            .emplace_back(levels.Contrast(), levels.NoBrighterThanEitherWall());
        door_boxes.push_back(w);
        (found ? c.found_floor : c.missed_floor)
            .emplace_back(FloorEdge(dy_integral, w.x, w.x + w.width, w.y, w.y + w.height), true);
        if (chroma.ok()) {
          const auto [dn, df] = ChromaDistance(chroma, box_left, box_right);
          (found ? c.found_near : c.missed_near).emplace_back(dn, true);
          (found ? c.found_far : c.missed_far).emplace_back(df, true);
        }
        drawn.emplace_back(w, found);
        missed |= !found;
      }
      // Every pair the leaf cue's geometry admits (it passes every gate before the contrast)
      // that overlaps no labelled door.
      for (const Segment& l : v)
        for (const Segment& rr : v) {
          const float xl = 0.5f * (l.a.x + l.b.x), xr = 0.5f * (rr.a.x + rr.b.x);
          if (xr <= xl) continue;
          const LeafGate gate = JudgeLeaf(integral, l, rr, leaf);
          if (gate != LeafGate::kContrast && gate != LeafGate::kBrighter &&
              gate != LeafGate::kPasses)
            continue;
          const float top = std::max(std::min(l.a.y, l.b.y), std::min(rr.a.y, rr.b.y));
          const float bottom = std::min(std::max(l.a.y, l.b.y), std::max(rr.a.y, rr.b.y));
          const float width = xr - xl, height = bottom - top;
          const cv::Rect2f box{xl, top, width, height};
          bool door = false;
          for (const cv::Rect2f& d : door_boxes) door |= IoU(box, d) >= 0.1f;
          if (door) continue;
          const LeafLevels levels = MeasureLeaf(integral, l, rr, leaf.wall_strip);
          c.other_leaf.emplace_back(levels.Contrast(), levels.NoBrighterThanEitherWall());
          c.other_floor.emplace_back(FloorEdge(dy_integral, xl, xr, top, bottom), true);
          if (chroma.ok()) {
            const auto [dn, df] = ChromaDistance(chroma, l, rr);
            c.other_near.emplace_back(dn, true);
            c.other_far.emplace_back(df, true);
          }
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
  std::printf("\nmissed doors by the first leaf-cue gate their nearest jamb pair fails:\n");
  for (const auto& [b, c] : by) {
    std::printf("%-14s", b.c_str());
    for (const auto& [gate, n] : c.missed_gate) std::printf("  %s %d", gate.c_str(), n);
    std::printf("\n");
  }
  std::printf("\nleaf levels on the label's box (doors) and on admissible pairs matching none:\n");
  for (const auto& [b, c] : by) {
    std::printf("%s\n  found  %s\n  missed %s\n  other  %s\n", b.c_str(),
                Describe(c.found_leaf).c_str(), Describe(c.missed_leaf).c_str(),
                Describe(c.other_leaf).c_str());
    std::printf("  floor line: found  %s\n              missed %s\n              other  %s\n",
                Describe(c.found_floor, "edge ratio", false).c_str(),
                Describe(c.missed_floor, "edge ratio", false).c_str(),
                Describe(c.other_floor, "edge ratio", false).c_str());
    for (const auto& [what, found, missed, other] :
         {std::tuple{"to the nearer wall ", &c.found_near, &c.missed_near, &c.other_near},
          std::tuple{"to the farther wall", &c.found_far, &c.missed_far, &c.other_far}})
      std::printf(
          "  chroma %s: found  %s\n                             missed %s\n                        "
          "     other  %s\n",
          what, Describe(*found, "Lab ab", false).c_str(),
          Describe(*missed, "Lab ab", false).c_str(), Describe(*other, "Lab ab", false).c_str());
  }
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
