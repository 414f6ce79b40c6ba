// Editing per-frame doorway labels: the bench's labelling mode keeps its boxes here, Qt-free,
// so every edit, hit test and file format is a pure function that tests can drive. Boxes are
// in source-image pixels (the labels file's own frame); the bench converts to its camera frame.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/eval.h"
#include "core/eval/video_labels.h"

namespace lintel {

// Where a point lands on a frame's boxes: which box (doors first, then distractors, the
// smallest box containing the point wins so a box inside another stays reachable) and which
// handle: a corner or an edge to resize, or the inside to move.
struct LabelHit {
  enum class Kind { kNone, kDoor, kDistractor } kind = Kind::kNone;
  int index = -1;
  // Bit flags of the edges the handle moves: a corner is two, an edge one, the inside none.
  enum Edge { kLeft = 1, kTop = 2, kRight = 4, kBottom = 8 };
  int edges = 0;
  bool operator==(const LabelHit&) const = default;
};

// `tolerance` in source px: how near an edge or corner counts as grabbing it.
LabelHit HitLabel(const VideoFrameLabels& labels, cv::Point2f p, float tolerance);

// `box` with the hit's edges moved by `delta` (source px), or moved whole when no edge is
// grabbed; never smaller than 2 px, edges that cross are swapped back into order.
cv::Rect2f DragBox(const cv::Rect2f& box, int edges, cv::Point2f delta);

// The box whose inclusive corner pixels are `a` and `b`, clipped to an image of `size`
// (size 0: not clipped).
cv::Rect2f BoxFromCorners(cv::Point2f a, cv::Point2f b, cv::Size size = {});

// `box` clipped to an image of `size` (size 0: unchanged): a label never reaches outside its
// image, which the labels reader refuses (a candidate's box may: its lintel is extrapolated).
cv::Rect2f ClipToImage(const cv::Rect2f& box, cv::Size size);

// `box` on whole pixels, as the labels file stores it (inclusive corners rounded).
cv::Rect2f SnapToPixels(const cv::Rect2f& box);

// A new door label for `box`: fully visible, near proposed from its height (kNearMinHeightPx).
VideoDoorLabel ProposeDoor(const cv::Rect2f& box);

// Every labelled frame of one source, by frame number. A frame with no boxes but present is a
// labelled frame with nothing in it (a true negative), distinct from a frame never labelled.
class LabelSet {
 public:
  LabelSet() = default;
  explicit LabelSet(const std::vector<VideoFrameLabels>& frames);

  bool Has(int frame) const { return frames_.count(frame) > 0; }
  // The frame's labels; an empty VideoFrameLabels with that frame number when unlabelled.
  VideoFrameLabels Get(int frame) const;
  void Set(const VideoFrameLabels& labels);  // marks the frame labelled
  void Erase(int frame);                     // the frame is unlabelled again
  int size() const { return int(frames_.size()); }
  std::vector<VideoFrameLabels> Frames() const;  // sorted by frame

  // The nearest labelled frame before / after `frame`, or nullopt.
  std::optional<int> Previous(int frame) const;
  std::optional<int> Next(int frame) const;

  // The labels file (JSON lines, video_labels.h), written atomically; false with *error and
  // the old file untouched on failure.
  bool SaveJsonl(const std::string& path, std::string* error) const;
  static std::optional<LabelSet> LoadJsonl(const std::string& path, std::string* error);

 private:
  std::map<int, VideoFrameLabels> frames_;
};

// YOLO classes for image folders (eval.h, DoorDetect's): doors are 0, "handle" 1, and the
// hard-negative distractor types "cabinet_door" and "fridge_door" 2 and 3. nullopt for a type
// YOLO has no class for.
std::optional<int> YoloClassOf(const std::string& distractor_type);
const char* DistractorTypeOfYoloClass(int cls);  // nullptr for 0 and unknown classes

// One image's YOLO label text (class cx cy w h, normalised) for an image of `size`; nullopt
// with *error naming the distractor YOLO cannot hold.
std::optional<std::string> ToYoloText(const VideoFrameLabels& labels, cv::Size size,
                                      std::string* error);
// The labels of YOLO boxes (eval.h's LoadYoloLabels) for frame `frame`; unknown classes are
// kept as distractors named "class N" so nothing read is dropped silently.
VideoFrameLabels FromYoloBoxes(int frame, const std::vector<LabelBox>& boxes);

}  // namespace lintel
