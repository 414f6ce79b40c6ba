// Loading labelled images and sim frames into memory.
#include "core/metrics/labelled_set.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/detect/preprocess.h"
#include "core/eval/sim_eval.h"
#include "core/eval/stills_labels.h"
#include "core/sources/image_file.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace fs = std::filesystem;

std::string LabelledSet::Description() const {
  int doors = 0;
  for (const LabelledItem& item : items) {
    if (item.truth) {
      for (const auto& o : item.truth->objects) doors += Required(o, SimScoreRules{});
    } else if (item.video) {
      for (const VideoDoorLabel& d : item.video->doors) doors += d.Required();
    } else {
      for (const LabelBox& l : item.labels) doors += l.cls == 0;
    }
  }
  if (groups.size() >= 2) {
    std::string names;
    for (const std::string& g : groups) names += (names.empty() ? "" : ", ") + g;
    return std::to_string(groups.size()) + " buildings (" + names +
           "): " + std::to_string(items.size()) + " images, " + std::to_string(doors) +
           " near, fully visible doors";
  }
  std::string name = kind == Kind::kSim ? source : fs::path(source).filename().string();
  if (name.empty()) name = source;
  const bool frames = kind == Kind::kSim || kind == Kind::kVideo;
  return name + ": " + std::to_string(items.size()) + (frames ? " frames, " : " images, ") +
         std::to_string(doors) +
         (kind == Kind::kSim                              ? " doorways to find"
          : kind == Kind::kVideo || kind == Kind::kStills ? " near, fully visible doors"
                                                          : " doors");
}

std::optional<LabelledItem> LoadImageItem(const std::string& image_path,
                                          const std::string& labels_dir, FrameFit fit,
                                          int source_index, std::string* error) {
  const cv::Mat image = ReadImageFile(image_path, error);
  if (image.empty()) return std::nullopt;
  const std::string label_path =
      (fs::path(labels_dir) / (fs::path(image_path).stem().string() + ".txt")).string();
  auto labels = LoadYoloLabels(label_path, image.size(), error);
  if (!labels) return std::nullopt;
  const CameraFrame camera = ToCameraFrame(image, fit);
  LabelledItem item;
  item.name = fs::path(image_path).filename().string();
  item.path = image_path;
  item.source_index = source_index;
  item.working = Preprocess(camera.image);
  item.frame_size = camera.image.size();
  item.scale = {camera.to_source_x, camera.to_source_y};
  item.labels = std::move(*labels);
  return item;
}

std::optional<LabelledSet> LoadImageSet(const std::string& images_dir,
                                        const std::string& labels_dir, FrameFit fit,
                                        const WorkControl& control, std::string* error) {
  const std::vector<std::string> images = ListImages(images_dir);
  if (images.empty()) {
    *error = images_dir + ": no images found";
    return std::nullopt;
  }
  LabelledSet set;
  set.kind = LabelledSet::Kind::kImages;
  set.source = images_dir;
  set.labels_dir = labels_dir;
  set.fit = fit;
  for (size_t i = 0; i < images.size(); ++i) {
    if (control.Cancelled()) {
      *error = "cancelled";
      return std::nullopt;
    }
    std::string why;
    auto item = LoadImageItem(images[i], labels_dir, fit, static_cast<int>(i), &why);
    if (item) {
      set.items.push_back(std::move(*item));
    } else {
      set.problems.push_back(why + " (skipped)");
    }
    if (control.progress)
      control.progress(static_cast<int>(i + 1), static_cast<int>(images.size()));
  }
  if (set.items.empty()) {
    *error = images_dir + ": no image could be used" +
             (set.problems.empty() ? std::string() : " (first problem: " + set.problems[0] + ")");
    return std::nullopt;
  }
  return set;
}

std::optional<LabelledSet> LoadSimSet(const std::string& spec, const SourceOptions& options,
                                      int max_frames, int stride, const WorkControl& control,
                                      std::string* error) {
  std::unique_ptr<SimSource> source = OpenSimSource(spec, options, error);
  if (!source) return std::nullopt;
  stride = std::max(1, stride);
  const int count = source->FrameCount();
  const int wanted = (count + stride - 1) / stride;
  const int total = max_frames >= 0 ? std::min(max_frames, wanted) : wanted;
  LabelledSet set;
  set.kind = LabelledSet::Kind::kSim;
  set.source = spec;
  for (int k = 0; k < total; ++k) {
    if (control.Cancelled()) {
      *error = "cancelled";
      return std::nullopt;
    }
    const int index = k * stride;
    sim::FrameTruth truth;
    const cv::Mat frame = source->RenderFrame(index, /*laser_on=*/false, &truth);
    LabelledItem item;
    item.name = "frame " + std::to_string(index);
    item.source_index = index;
    item.working = Preprocess(frame);
    item.frame_size = frame.size();
    item.truth = std::move(truth);
    set.items.push_back(std::move(item));
    if (control.progress) control.progress(k + 1, total);
  }
  if (set.items.empty()) {
    *error = spec + ": no frames";
    return std::nullopt;
  }
  return set;
}

std::optional<LabelledSet> LoadVideoSet(const std::string& source_spec,
                                        const std::string& labels_file, FrameFit fit, int first,
                                        int last, const WorkControl& control, std::string* error) {
  auto labels = LoadVideoLabels(labels_file, error);
  if (!labels) return std::nullopt;
  std::vector<VideoFrameLabels> wanted;
  for (VideoFrameLabels& f : *labels)
    if (f.frame >= first && (last < 0 || f.frame <= last)) wanted.push_back(std::move(f));
  if (wanted.empty()) {
    *error = labels_file + ": no labelled frame in " + std::to_string(first) + "-" +
             (last < 0 ? "end" : std::to_string(last));
    return std::nullopt;
  }
  std::unique_ptr<FrameSource> source = OpenFrameSource(source_spec, error);
  if (!source) return std::nullopt;
  LabelledSet set;
  set.kind = LabelledSet::Kind::kVideo;
  set.source = source_spec;
  set.labels_dir = labels_file;
  set.fit = fit;
  // Decode order, as the labels count frames; a seek would be faster on a long video but is
  // not exact on every codec.
  size_t next = 0;
  while (next < wanted.size()) {
    if (control.Cancelled()) {
      *error = "cancelled";
      return std::nullopt;
    }
    FrameRead read = source->Read();
    if (read.status == FrameRead::Status::kEnd) break;
    if (read.status == FrameRead::Status::kError) {
      set.problems.push_back(read.error);
      if (!source->CanContinueAfterError()) break;
      continue;
    }
    if (read.index != wanted[next].frame) continue;
    const CameraFrame camera = ToCameraFrame(read.image, fit);
    LabelledItem item;
    item.name = "frame " + std::to_string(read.index);
    item.path = source_spec;
    item.source_index = read.index;
    item.working = Preprocess(camera.image);
    item.frame_size = camera.image.size();
    item.scale = {camera.to_source_x, camera.to_source_y};
    item.video = std::move(wanted[next]);
    set.items.push_back(std::move(item));
    ++next;
    if (control.progress) control.progress(static_cast<int>(next), static_cast<int>(wanted.size()));
  }
  for (; next < wanted.size(); ++next)
    set.problems.push_back(labels_file + ": frame " + std::to_string(wanted[next].frame) +
                           " is past the end of " + source_spec + " (skipped)");
  if (set.items.empty()) {
    *error = source_spec + ": none of the labelled frames could be read";
    return std::nullopt;
  }
  return set;
}

std::optional<LabelledSet> LoadStillsSet(const std::string& labels_file,
                                         const std::string& images_dir, FrameFit fit,
                                         const WorkControl& control, std::string* error) {
  auto stills = LoadStillsLabels(labels_file, error);
  if (!stills) return std::nullopt;
  LabelledSet set;
  set.kind = LabelledSet::Kind::kStills;
  set.source = images_dir;
  set.labels_dir = labels_file;
  set.fit = fit;
  for (size_t i = 0; i < stills->size(); ++i) {
    if (control.Cancelled()) {
      *error = "cancelled";
      return std::nullopt;
    }
    StillLabels& s = (*stills)[i];
    const std::string path = (fs::path(images_dir) / s.image).string();
    std::string why;
    const cv::Mat stored = ReadImageFile(path, &why);
    if (stored.empty()) {
      set.problems.push_back(why + " (skipped)");
      continue;
    }
    const CameraFrame camera = ToCameraFrame(UprightStill(stored, s), fit);
    LabelledItem item;
    item.name = s.image;
    item.path = path;
    item.source_index = int(i);
    item.working = Preprocess(camera.image);
    item.frame_size = camera.image.size();
    item.scale = {camera.to_source_x, camera.to_source_y};
    item.video = std::move(s.labels);
    set.items.push_back(std::move(item));
    if (control.progress) control.progress(int(i + 1), int(stills->size()));
  }
  if (set.items.empty()) {
    *error = labels_file + ": none of its images could be read from " + images_dir +
             (set.problems.empty() ? std::string() : " (first: " + set.problems[0] + ")");
    return std::nullopt;
  }
  return set;
}

std::string GuessLabelsDir(const std::string& images_dir) {
  fs::path dir(images_dir);
  if (!dir.has_filename()) dir = dir.parent_path();  // "images/"
  const fs::path beside = dir.parent_path() / "labels";
  std::error_code ec;
  if (fs::is_directory(beside, ec)) return beside.string();
  return images_dir;
}

ItemSplit SplitItems(const LabelledSet& set, double fraction, int only_group) {
  const size_t groups = std::max<size_t>(1, set.groups.size());
  std::vector<std::vector<int>> of_group(groups);
  for (size_t i = 0; i < set.items.size(); ++i)
    of_group[size_t(std::clamp(set.items[i].group, 0, int(groups) - 1))].push_back(int(i));
  ItemSplit split;
  for (size_t g = 0; g < groups; ++g) {
    const std::vector<int>& mine = of_group[g];
    const bool split_this = only_group < 0 || int(g) == only_group;
    const size_t first =
        split_this ? std::max<size_t>(1, size_t(std::lround(fraction * double(mine.size()))))
                   : mine.size();
    for (size_t k = 0; k < mine.size(); ++k)
      (k < first ? split.train : split.judge).push_back(mine[k]);
  }
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.judge.begin(), split.judge.end());
  return split;
}

LabelledSet SubSet(const LabelledSet& set, const std::vector<int>& items) {
  LabelledSet out = set;
  out.items.clear();
  for (int i : items) out.items.push_back(set.items[size_t(i)]);
  return out;
}

}  // namespace lintel
