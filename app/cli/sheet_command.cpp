// `lintel --no-gui sheet --out FILE.png`: every built-in scene in one picture, a row each:
// the frame with the laser off, with the laser on, and the detector's candidates over the
// ground truth.
#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/commands.h"
#include "app/cli/eval_outputs.h"
#include "app/cli/sim_report.h"
#include "core/detect/draw.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/sim/scene_json.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace {

void Caption(cv::Mat* tile, const std::string& text) {
  cv::rectangle(*tile, cv::Rect(0, 0, tile->cols, 22), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(*tile, text, {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
}

}  // namespace

int RunSheet(const SheetArgs& o, const Config& config) {
  std::vector<cv::Mat> rows;
  for (const std::string& name : sim::BuiltinSceneNames()) {
    std::string error;
    auto source = OpenSimSource("sim:" + name, o.sim, &error);
    if (!source) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
    const int frame = std::min(source->FrameCount() - 1, int(o.sheet_time_s * source->Fps()));
    sim::FrameTruth truth;
    const cv::Mat off = source->RenderFrame(frame, false, &truth);
    const cv::Mat on = source->RenderFrame(frame, true, nullptr);
    const FrameResult result = DetectDoorways(off, config.detector);
    const auto boxes = DoorBoxesInSource(result, {});
    const SimFrameScore score = ScoreSimFrame(boxes, truth, {o.min_iou, o.hard_negative_iou});
    cv::Mat doors = DrawSimTruth(DrawDoors(off, result), truth, score, boxes);
    cv::Mat tiles[3];
    const cv::Mat* src[3] = {&off, &on, &doors};
    const char* what[3] = {"laser off", "laser on", "candidates over ground truth"};
    for (int i = 0; i < 3; ++i) {
      cv::resize(*src[i], tiles[i], cv::Size(320, 240), 0, 0, cv::INTER_AREA);
      char text[160];
      std::snprintf(text, sizeof(text), "%s  t=%.1fs  %s", name.c_str(), frame / source->Fps(),
                    what[i]);
      Caption(&tiles[i], text);
    }
    cv::Mat row;
    cv::hconcat(tiles, 3, row);
    rows.push_back(row);
  }
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  std::string error;
  if (!WriteImageFile(o.out, sheet, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  std::cerr << "lintel: " << rows.size() << " scenes -> " << o.out << "\n";
  return kExitOk;
}

}  // namespace lintel
