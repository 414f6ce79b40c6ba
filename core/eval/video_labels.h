// Per-frame doorway labels for a video or recording, in the format of the real corridor's
// labels (shared/data/corridor-c270_2): one JSON object per line, sorted by frame,
//   {"frame": 15, "doors": [{"bbox": [x0, y0, x1, y1], "visible": "full"|"partial",
//    "near": "yes"|"no"}], "distractors": [{"bbox": [x0, y0, x1, y1], "type": "corridor_end"}]}
// with inclusive integer pixel boxes in the video's own frame. Recall counts near, fully
// visible doors; a detection on any other labelled door is neither found nor false; every
// other detection is a false positive, grouped by the distractor it overlaps.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lintel {

struct VideoDoorLabel {
  cv::Rect2f box;    // source px; x, y the top-left, width = x1 - x0 + 1
  bool full = true;  // visible: both jambs and the lintel in view for most of their length
  bool near = true;  // at least 150 px tall
  bool Required() const { return full && near; }
};

struct VideoDistractor {
  cv::Rect2f box;
  std::string type;  // corridor_end, display_case, bulletin_board, doorway_reveal, ...
};

struct VideoFrameLabels {
  int frame = 0;  // in decode order from 0
  std::vector<VideoDoorLabel> doors;
  std::vector<VideoDistractor> distractors;
};

// Every line of `text`; nullopt with *error "ORIGIN:LINE: what" at the first bad line (bad
// JSON, unknown key, bad box, frames out of order): nothing is loaded from a bad file.
std::optional<std::vector<VideoFrameLabels>> ParseVideoLabels(std::string_view text,
                                                              const std::string& origin,
                                                              std::string* error);
std::optional<std::vector<VideoFrameLabels>> LoadVideoLabels(const std::string& path,
                                                             std::string* error);
// The file's text for `labels` (sorted by frame), as ParseVideoLabels reads it back.
std::string VideoLabelsToJsonl(const std::vector<VideoFrameLabels>& labels);

// "near" is proposed from the box's height, as the labels define it: 150 px of a 480-row
// frame, and the same share of any other image's height (stills).
inline constexpr float kNearMinHeightPx = 150;
inline constexpr float kNearMinHeightShare = kNearMinHeightPx / 480;

// The "doors" and "distractors" of one labelled image (a video frame, a still) from `j`:
// false with *why ("doors[2]: bbox ...") at the first bad one. A door's "near" defaults to a
// box at least near_min_height px tall.
bool ReadDoorLabels(const nlohmann::json& j, float near_min_height, VideoFrameLabels* out,
                    std::string* why);
nlohmann::json DoorLabelsJson(const VideoFrameLabels& f);  // {"doors": [...], "distractors": [...]}

struct VideoFrameScore {
  int required = 0;                 // near, fully visible doors in the frame
  std::vector<int> detection_door;  // per detection: the door it matched, -1 none
  std::vector<int>
      detection_distractor;  // per unmatched detection: the distractor it overlaps most, -1 none
  std::vector<int> missed;   // required doors no detection matched
};

// Greedy in detection order (best first): each detection takes the unmatched door it
// overlaps most with IoU >= min_iou; an unmatched one is grouped with the distractor it
// overlaps most with IoU >= distractor_iou.
VideoFrameScore ScoreVideoFrame(const std::vector<cv::Rect2f>& detections,
                                const VideoFrameLabels& labels, double min_iou,
                                double distractor_iou);

}  // namespace lintel
