#include "core/eval/label_edit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/util/atomic_file.h"

namespace lintel {
namespace {

constexpr float kMinSide = 2;  // source px: a box never collapses to a line

int EdgesNear(const cv::Rect2f& b, cv::Point2f p, float tol) {
  const bool inside_x = p.x >= b.x - tol && p.x <= b.x + b.width + tol;
  const bool inside_y = p.y >= b.y - tol && p.y <= b.y + b.height + tol;
  if (!inside_x || !inside_y) return -1;
  int edges = 0;
  if (std::abs(p.x - b.x) <= tol)
    edges |= LabelHit::kLeft;
  else if (std::abs(p.x - (b.x + b.width)) <= tol)
    edges |= LabelHit::kRight;
  if (std::abs(p.y - b.y) <= tol)
    edges |= LabelHit::kTop;
  else if (std::abs(p.y - (b.y + b.height)) <= tol)
    edges |= LabelHit::kBottom;
  const bool strictly_inside = b.contains(p);
  if (edges == 0 && !strictly_inside) return -1;
  return edges;
}

}  // namespace

LabelHit HitLabel(const VideoFrameLabels& labels, cv::Point2f p, float tolerance) {
  LabelHit best;
  float best_area = 0;
  auto consider = [&](LabelHit::Kind kind, int index, const cv::Rect2f& box) {
    const int edges = EdgesNear(box, p, tolerance);
    if (edges < 0) return;
    // A grabbed edge beats any inside; among equals the smaller box (one inside another).
    const float area = box.area();
    const bool better = best.kind == LabelHit::Kind::kNone || (edges != 0 && best.edges == 0) ||
                        ((edges != 0) == (best.edges != 0) && area < best_area);
    if (better) {
      best = {kind, index, edges};
      best_area = area;
    }
  };
  for (size_t i = 0; i < labels.doors.size(); ++i)
    consider(LabelHit::Kind::kDoor, int(i), labels.doors[i].box);
  for (size_t i = 0; i < labels.distractors.size(); ++i)
    consider(LabelHit::Kind::kDistractor, int(i), labels.distractors[i].box);
  return best;
}

cv::Rect2f DragBox(const cv::Rect2f& box, int edges, cv::Point2f delta) {
  if (edges == 0) return {box.x + delta.x, box.y + delta.y, box.width, box.height};
  float x0 = box.x, y0 = box.y, x1 = box.x + box.width, y1 = box.y + box.height;
  if (edges & LabelHit::kLeft) x0 += delta.x;
  if (edges & LabelHit::kRight) x1 += delta.x;
  if (edges & LabelHit::kTop) y0 += delta.y;
  if (edges & LabelHit::kBottom) y1 += delta.y;
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  return {x0, y0, std::max(kMinSide, x1 - x0), std::max(kMinSide, y1 - y0)};
}

cv::Rect2f BoxFromCorners(cv::Point2f a, cv::Point2f b, cv::Size size) {
  float x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x), y0 = std::min(a.y, b.y),
        y1 = std::max(a.y, b.y);
  if (size.width > 0 && size.height > 0) {
    x0 = std::clamp(x0, 0.f, float(size.width - 1));
    x1 = std::clamp(x1, 0.f, float(size.width - 1));
    y0 = std::clamp(y0, 0.f, float(size.height - 1));
    y1 = std::clamp(y1, 0.f, float(size.height - 1));
  }
  // Inclusive pixel corners, as the labels file writes them (width = x1 - x0 + 1).
  return {x0, y0, std::max(kMinSide, x1 - x0 + 1), std::max(kMinSide, y1 - y0 + 1)};
}

cv::Rect2f ClipToImage(const cv::Rect2f& box, cv::Size size) {
  if (size.width <= 0 || size.height <= 0) return box;
  return BoxFromCorners({box.x, box.y}, {box.x + box.width - 1, box.y + box.height - 1}, size);
}

cv::Rect2f SnapToPixels(const cv::Rect2f& b) {
  const float x0 = std::round(b.x), y0 = std::round(b.y);
  const float x1 = std::max(x0 + kMinSide - 1, std::round(b.x + b.width - 1));
  const float y1 = std::max(y0 + kMinSide - 1, std::round(b.y + b.height - 1));
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

VideoDoorLabel ProposeDoor(const cv::Rect2f& box) {
  VideoDoorLabel d;
  d.box = box;
  d.full = true;
  d.near = box.height >= kNearMinHeightPx;
  return d;
}

LabelSet::LabelSet(const std::vector<VideoFrameLabels>& frames) {
  for (const VideoFrameLabels& f : frames) frames_[f.frame] = f;
}

VideoFrameLabels LabelSet::Get(int frame) const {
  const auto it = frames_.find(frame);
  if (it != frames_.end()) return it->second;
  VideoFrameLabels empty;
  empty.frame = frame;
  return empty;
}

void LabelSet::Set(const VideoFrameLabels& labels) { frames_[labels.frame] = labels; }
void LabelSet::Erase(int frame) { frames_.erase(frame); }

std::vector<VideoFrameLabels> LabelSet::Frames() const {
  std::vector<VideoFrameLabels> out;
  for (const auto& [frame, labels] : frames_) out.push_back(labels);
  return out;
}

std::optional<int> LabelSet::Previous(int frame) const {
  auto it = frames_.lower_bound(frame);
  if (it == frames_.begin()) return std::nullopt;
  return std::prev(it)->first;
}

std::optional<int> LabelSet::Next(int frame) const {
  const auto it = frames_.upper_bound(frame);
  if (it == frames_.end()) return std::nullopt;
  return it->first;
}

bool LabelSet::SaveJsonl(const std::string& path, std::string* error) const {
  return WriteFileAtomically(path, VideoLabelsToJsonl(Frames()), error);
}

std::optional<LabelSet> LabelSet::LoadJsonl(const std::string& path, std::string* error) {
  auto frames = LoadVideoLabels(path, error);
  if (!frames) return std::nullopt;
  return LabelSet(*frames);
}

std::optional<int> YoloClassOf(const std::string& type) {
  if (type == "handle") return 1;
  if (type == "cabinet_door") return 2;
  if (type == "fridge_door") return 3;
  int cls = 0;
  char tail = 0;
  if (std::sscanf(type.c_str(), "class %d%c", &cls, &tail) == 1 && cls > 0) return cls;
  return std::nullopt;
}

const char* DistractorTypeOfYoloClass(int cls) {
  if (cls == 1) return "handle";
  if (cls == 2) return "cabinet_door";
  if (cls == 3) return "fridge_door";
  return nullptr;
}

std::optional<std::string> ToYoloText(const VideoFrameLabels& labels, cv::Size size,
                                      std::string* error) {
  std::ostringstream out;
  const double w = size.width, h = size.height;
  auto line = [&](int cls, const cv::Rect2f& b) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%d %.6f %.6f %.6f %.6f\n", cls, (b.x + b.width / 2.0) / w,
                  (b.y + b.height / 2.0) / h, b.width / w, b.height / h);
    out << buf;
  };
  for (const VideoDoorLabel& d : labels.doors) line(0, d.box);
  for (const VideoDistractor& d : labels.distractors) {
    const auto cls = YoloClassOf(d.type);
    if (!cls) {
      if (error)
        *error = "frame " + std::to_string(labels.frame) + ": a \"" + d.type +
                 "\" distractor has no YOLO class (cabinet_door is 2, fridge_door 3)";
      return std::nullopt;
    }
    line(*cls, d.box);
  }
  return out.str();
}

VideoFrameLabels FromYoloBoxes(int frame, const std::vector<LabelBox>& boxes) {
  VideoFrameLabels out;
  out.frame = frame;
  for (const LabelBox& b : boxes) {
    if (b.cls == 0) {
      out.doors.push_back(ProposeDoor(b.box));
    } else {
      const char* type = DistractorTypeOfYoloClass(b.cls);
      out.distractors.push_back({b.box, type ? type : "class " + std::to_string(b.cls)});
    }
  }
  return out;
}

}  // namespace lintel
