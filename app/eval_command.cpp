// `lintel --no-gui eval`: detection quality against YOLO-labelled images.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "core/eval.h"
#include "core/frame_source.h"
#include "core/pipeline.h"
#include "core/result_json.h"

namespace lintel {
namespace {

// Evaluation picture: labelled doors green, cabinet/fridge boxes grey, detections yellow when
// they match a door and red when they do not.
void SaveEvalImage(const std::string& path, const cv::Mat& camera_image, const SourceScale& scale,
                   const std::vector<LabelBox>& labels, const std::vector<cv::Rect2f>& detections,
                   double min_iou) {
  cv::Mat out = camera_image.clone();
  auto to_frame = [&](const cv::Rect2f& r) {
    return cv::Rect(cvRound(r.x / scale.x), cvRound(r.y / scale.y), cvRound(r.width / scale.x),
                    cvRound(r.height / scale.y));
  };
  for (const LabelBox& l : labels) {
    if (l.cls == 0) cv::rectangle(out, to_frame(l.box), cv::Scalar(0, 200, 0), 2);
    if (l.cls == 2 || l.cls == 3) cv::rectangle(out, to_frame(l.box), cv::Scalar(160, 160, 160), 1);
  }
  for (const cv::Rect2f& d : detections) {
    const ImageScore s = ScoreImage({d}, labels, min_iou);
    cv::rectangle(out, to_frame(d),
                  s.true_positives ? cv::Scalar(0, 255, 255) : cv::Scalar(0, 0, 255), 2);
  }
  cv::imwrite(path, out);
}

}  // namespace

int RunEval(const CliOptions& o, const Config& config) {
  namespace fs = std::filesystem;
  if (o.images_dir.empty()) return RunSimEval(o, config);
  const std::vector<std::string> images = ListImages(o.images_dir);
  if (images.empty()) {
    std::cerr << "lintel: " << o.images_dir << ": no images found\n";
    return kExitCannotOpen;
  }
  std::ofstream details;
  if (!o.out.empty()) {
    details.open(o.out, std::ios::trunc);
    if (!details) {
      std::cerr << "lintel: " << o.out << ": cannot open for writing\n";
      return kExitCannotOpen;
    }
  }
  InstallInterruptHandlers();
  Progress progress(static_cast<int>(images.size()), !o.quiet);
  EvalSummary summary;
  int problems = 0, done = 0;
  for (const std::string& path : images) {
    if (InterruptRequested()) break;
    const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (image.empty()) {
      std::cerr << "\nlintel: " << path << ": cannot decode image (skipped)\n";
      ++problems;
      continue;
    }
    std::string error;
    const std::string label_path =
        (fs::path(o.labels_dir) / (fs::path(path).stem().string() + ".txt")).string();
    const auto labels = LoadYoloLabels(label_path, image.size(), &error);
    if (!labels) {
      std::cerr << "\nlintel: " << error << " (image skipped)\n";
      ++problems;
      continue;
    }
    const CameraFrame camera = ToCameraFrame(image, o.frame_fit);
    const FrameResult result = DetectDoorways(camera.image, config.detector);
    const SourceScale scale{camera.to_source_x, camera.to_source_y};
    const std::vector<cv::Rect2f> detections = DoorBoxesInSource(result, scale);
    const ImageScore score = ScoreImage(detections, *labels, o.min_iou, o.hard_negative_iou);
    summary.Add(score);
    if (!o.save_dir.empty()) {
      std::error_code ec;
      fs::create_directories(o.save_dir, ec);
      SaveEvalImage((fs::path(o.save_dir) / (fs::path(path).stem().string() + ".png")).string(),
                    camera.image, scale, *labels, detections, o.min_iou);
    }
    if (details) {
      nlohmann::json line =
          FrameResultJson(result, path, done, fs::path(path).filename().string(), scale);
      line["eval"] = {{"doors", score.doors},
                      {"true_positives", score.true_positives},
                      {"false_positives", score.false_positives},
                      {"hard_negative_hits", score.hard_negative_hits},
                      {"missed", score.missed}};
      details << line.dump() << "\n";
    }
    progress.Update(++done);
  }
  progress.Finish(done);
  std::printf("images %d  doors %d  detections %d  true positives %d\n", summary.images,
              summary.doors, summary.detections, summary.true_positives);
  std::printf("recall %.3f  precision %.3f  false positives/image %.3f  hard-negative hits %d\n",
              summary.Recall(), summary.Precision(), summary.FalsePositivesPerImage(),
              summary.hard_negative_hits);
  std::printf(
      "(match: IoU >= %.2f with a class-0 box, one detection per door; hard negative: "
      "an unmatched detection with IoU >= %.2f on a class 2 or 3 box)\n",
      o.min_iou, o.hard_negative_iou);
  if (InterruptRequested()) return kExitInterrupted;
  return problems ? kExitPartial : kExitOk;
}

}  // namespace lintel
