// The doorway candidate search: all stages, with every intermediate result and its timing.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/detect/types.h"
#include "core/params/params.h"

namespace lintel {

// Everything one frame produced, so each GUI pane and the runner can show its stage.
// Segments and doors are in working-image pixels (half the frame); multiply by
// `working_to_frame` for frame pixels.
struct FrameResult {
  cv::Size frame_size;
  double working_to_frame = 2.0;
  cv::Mat working;           // grey, half resolution (8-bit)
  cv::Mat vertical_edges;    // 8-bit, 0 = no edge
  cv::Mat horizontal_edges;  // 8-bit, empty when fewer than two jambs were found
  Segments raw_vertical;
  Segments merged_vertical;
  Segments raw_horizontal;
  Segments merged_horizontal;
  int lowest_top = -1;      // working row of the lowest jamb top (-1: none)
  int horizontal_rows = 0;  // rows [0, horizontal_rows) were searched for lintels
  DoorCandidates doors;     // best first
  std::vector<StageTime> timings;
  double total_ms = 0.0;
};

// Runs the candidate search on one 8-bit BGR (or grey) frame.
FrameResult DetectDoorways(const cv::Mat& frame, const DetectorParams& params);

// The same from a working image already made by Preprocess (labelled sets cache these);
// `preprocess_ms` is recorded as that stage's time.
FrameResult DetectInWorking(const cv::Mat& working, cv::Size frame_size,
                            const DetectorParams& params, double preprocess_ms = 0);

// The trained scorer's candidate gates at `rows` working rows, and its suppression of a
// doorway found twice (shared with its training, core/tune/door_model_train.h).
struct PairOptions;
struct MeasuredCandidates;
PairOptions ModelPairOptions(const DetectorParams& params, int rows);
DoorCandidates SuppressModelOverlaps(DoorCandidates doors);
// The trained scorer's candidates of a result the pipeline made with a model set (any model:
// MeasureOnlyModel() for training), with their measurements.
MeasuredCandidates ModelCandidates(const FrameResult& result, const DetectorParams& params);

// The stage names, in order, as they appear in FrameResult::timings.
const std::vector<const char*>& StageNames();

}  // namespace lintel
