// Doorway labels for still images from anywhere (a phone's photos of a building, a robot's
// frames, another project's dataset): one JSON object per line, one line per image,
//
//   {"image": "263373.0215845.jpg",                  the file, relative to the images folder
//    "repository": "owner/name", "commit": "...", "path": "data/images/test/...",
//    "md5": "...",                                   where it came from (the manifest)
//    "rotate": 90,                                   clockwise degrees that make it upright
//    "width": 640, "height": 360,                    the upright image the boxes are drawn on
//    "doors": [{"bbox": [x0, y0, x1, y1], "visible": "full", "near": "yes"}],
//    "distractors": [{"bbox": [x0, y0, x1, y1], "type": "cabinet"}]}
//
// Boxes are inclusive pixels of the upright image at width x height: a stored file whose
// rotated size differs (a dataset that stretched its images to a square) is resized to it.
// "near" defaults to a box at least kNearMinHeightShare of the image's height tall (150 of
// 480 rows), so photos, stills and video frames are scored alike.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/eval/video_labels.h"

namespace lintel {

struct StillLabels {
  std::string image;                          // relative to the images folder
  std::string repository, commit, path, md5;  // provenance ("" when unknown)
  int rotate = 0;                             // 0, 90, 180 or 270, clockwise
  int width = 0, height = 0;                  // the upright labelled image
  VideoFrameLabels labels;                    // frame: the line's index
};

// Every line; nullopt with *error "ORIGIN:LINE: what" at the first bad one (nothing loaded).
std::optional<std::vector<StillLabels>> ParseStillsLabels(std::string_view text,
                                                          const std::string& origin,
                                                          std::string* error);
std::optional<std::vector<StillLabels>> LoadStillsLabels(const std::string& path,
                                                         std::string* error);
std::string StillsLabelsToJsonl(const std::vector<StillLabels>& stills);

// The upright image the labels are drawn on: `stored` rotated and resized to width x height.
cv::Mat UprightStill(const cv::Mat& stored, const StillLabels& still);

}  // namespace lintel
