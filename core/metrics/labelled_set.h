// A labelled set held in memory for repeated evaluation: YOLO-labelled images, or frames of
// a sim: scene with their ground truth. Each item keeps only the detector's working image
// (grey, half size), so the set can be scored again for every parameter change without
// decoding or rendering anything.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/detect/result_json.h"
#include "core/eval/eval.h"
#include "core/eval/video_labels.h"
#include "core/sim/truth.h"
#include "core/sources/camera_frame.h"
#include "core/sources/frame_source.h"

namespace lintel {

struct LabelledItem {
  std::string name;                       // image file name, or "frame 12"
  std::string path;                       // image file ("" for sim frames)
  int source_index = 0;                   // where the item is in its source as the GUI opens it
  cv::Mat working;                        // Preprocess() of the camera frame
  cv::Size frame_size;                    // the camera frame's
  SourceScale scale;                      // camera frame px -> source px (labels are in source px)
  std::vector<LabelBox> labels;           // image sets
  std::optional<sim::FrameTruth> truth;   // sim sets
  std::optional<VideoFrameLabels> video;  // video sets (labels in source px)
  int group = 0;                          // its building, in a set made from a suite
};

struct LabelledSet {
  enum class Kind { kImages, kSim, kVideo, kStills };
  Kind kind = Kind::kImages;
  std::string source;      // what the GUI opens to show the items: the image folder or sim:SCENE
  std::string labels_dir;  // images: the YOLO folder; video and stills: the labels file
  FrameFit fit = FrameFit::kFit;
  std::vector<LabelledItem> items;
  std::vector<std::string> problems;  // items skipped, each "file: why"
  // The buildings of a set made from a suite (LabelledItem::group indexes them); empty for a
  // set of one source.
  std::vector<std::string> groups;
  std::vector<Kind> group_kinds;    // each group's own kind (its frames may be a video's)
  std::string Description() const;  // "doors/images: 133 images, 105 doors"
};

// A set split for "tune on part of a building, judge on the rest": of each group (or of the
// one set), the first `fraction` of its items in the set's order (a video's frames in time,
// a stills file's lines) train and the rest judge; a group of one item trains. With
// `only_group` >= 0 only that group is split and every item of the others trains.
struct ItemSplit {
  std::vector<int> train, judge;  // item indices, ascending
};
ItemSplit SplitItems(const LabelledSet& set, double fraction, int only_group = -1);
// A copy of the set holding only `items` (images are shared, not copied), groups kept.
LabelledSet SubSet(const LabelledSet& set, const std::vector<int>& items);

// Progress (items done, total) and cancellation for the slow operations. The callback may
// be called from worker threads.
struct WorkControl {
  std::function<void(int done, int total)> progress;
  const std::atomic<bool>* cancel = nullptr;
  bool Cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

// Every image in `images_dir` with a label file of the same stem in `labels_dir`. An image
// that cannot be decoded or whose labels are malformed is skipped and named in problems.
// nullopt with *error when the folder has no images or the load was cancelled.
std::optional<LabelledSet> LoadImageSet(const std::string& images_dir,
                                        const std::string& labels_dir, FrameFit fit,
                                        const WorkControl& control, std::string* error);

// Frames of a sim: scene (every `stride`-th, at most `max_frames`; -1 all), laser off.
std::optional<LabelledSet> LoadSimSet(const std::string& spec, const SourceOptions& options,
                                      int max_frames, int stride, const WorkControl& control,
                                      std::string* error);

// The labelled frames of a video (or any seekable source) from a video labels file, those with
// first <= frame <= last (last < 0: to the end). Frames are decoded in order. nullopt with
// *error for a bad labels file (nothing loaded), a source that cannot be opened, or no
// labelled frame in range; a labelled frame past the video's end is named in problems.
std::optional<LabelledSet> LoadVideoSet(const std::string& source, const std::string& labels_file,
                                        FrameFit fit, int first, int last,
                                        const WorkControl& control, std::string* error);

// The labelled images of a stills labels file (core/eval/stills_labels.h), their files in
// `images_dir`, each made upright as its line says. An image that cannot be read is skipped
// and named in problems; nullopt with *error for a bad labels file or no image at all.
std::optional<LabelledSet> LoadStillsSet(const std::string& labels_file,
                                         const std::string& images_dir, FrameFit fit,
                                         const WorkControl& control, std::string* error);

// One labelled image as the set holds it (shared by eval, which streams them one by one).
std::optional<LabelledItem> LoadImageItem(const std::string& image_path,
                                          const std::string& labels_dir, FrameFit fit,
                                          int source_index, std::string* error);

// A default labels folder for an images folder: "labels" beside it (YOLO layout), else the
// images folder itself.
std::string GuessLabelsDir(const std::string& images_dir);

}  // namespace lintel
