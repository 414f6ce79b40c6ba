// `lintel --no-gui eval`: detection quality against YOLO-labelled images.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/commands.h"
#include "app/cli/eval_outputs.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/eval/eval.h"
#include "core/eval/stills_labels.h"
#include "core/metrics/set_metrics.h"
#include "core/metrics/suite.h"
#include "core/sources/frame_source.h"
#include "core/sources/image_file.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

// Evaluation picture: labelled doors green, cabinet/fridge boxes grey, detections yellow when
// they match a door and red when they do not.
cv::Mat EvalImage(const cv::Mat& camera_image, const SourceScale& scale,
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
  return out;
}

// The same for a labelled video frame: near, fully visible doors green, other doors thin
// green, distractors grey; detections yellow when they found a door, red when not.
cv::Mat DrawVideoEval(const cv::Mat& camera_image, const LabelledItem& item,
                      const ItemOutcome& outcome) {
  cv::Mat out = camera_image.clone();
  auto to_frame = [&](const cv::Rect2f& r) {
    return cv::Rect(cvRound(r.x / item.scale.x), cvRound(r.y / item.scale.y),
                    cvRound(r.width / item.scale.x), cvRound(r.height / item.scale.y));
  };
  if (item.video) {
    for (const auto& d : item.video->doors)
      cv::rectangle(out, to_frame(d.box), cv::Scalar(0, 200, 0), d.Required() ? 2 : 1);
    for (const auto& d : item.video->distractors)
      cv::rectangle(out, to_frame(d.box), cv::Scalar(160, 160, 160), 1);
  }
  for (const DetectionOutcome& d : outcome.detections)
    cv::rectangle(out, to_frame(d.box),
                  d.true_positive ? cv::Scalar(0, 255, 255) : cv::Scalar(0, 0, 255), 2);
  return out;
}

// Prints a set's figures the way eval does for every kind of set (`item`: "image" or "frame");
// writes --summary.
int ReportSet(const EvalArgs& o, const Config& config, const SetMetrics& m, const char* item) {
  std::printf("%ss %d  doors %d  detections %d  true positives %d\n", item, m.items, m.doors,
              m.detections, m.true_positives);
  std::printf("recall %.3f  precision %.3f  false positives/%s %.3f  hard-negative hits %d\n",
              m.Recall(), m.Precision(), item, m.FalsePositivesPerItem(), m.hard_negative_hits);
  std::printf(
      "F1 %.3f at score >= %.2f (score.min); best F1 %.3f at score >= %.2f "
      "(recall %.3f, precision %.3f)\n",
      m.F1(), config.detector.score.min, m.best.f1, m.best.threshold, m.best.recall,
      m.best.precision);
  if (!m.false_positives_by_kind.empty()) {
    std::printf("false positives by what they overlap:");
    for (const auto& [kind, n] : m.false_positives_by_kind)
      std::printf("  %s %d (%.3f/%s)", kind.c_str(), n, m.items ? double(n) / m.items : 0.0, item);
    std::printf("\n");
  }
  if (!o.summary_file.empty() && !WriteSummary(o.summary_file, MetricsJson(m)))
    return kExitCannotOpen;
  return kExitOk;
}

// The per-item line of --out: the detector's result and how it scored.
nlohmann::json ItemLine(const FrameResult& result, const std::string& source, int index,
                        const LabelledItem& item, const ItemOutcome& outcome) {
  nlohmann::json line =
      FrameResultJson(result, source, index, item.path.empty() ? "" : item.name, item.scale);
  int tp = 0, fp = 0, hn = 0;
  nlohmann::json kinds = nlohmann::json::object();
  for (const DetectionOutcome& d : outcome.detections) {
    if (!d.counted) continue;
    tp += d.true_positive;
    fp += !d.true_positive;
    hn += d.hard_negative;
    if (!d.true_positive && !d.false_kind.empty())
      kinds[d.false_kind] = kinds.value(d.false_kind, 0) + 1;
  }
  line["eval"] = {{"doors", outcome.doors},
                  {"true_positives", tp},
                  {"false_positives", fp},
                  {"hard_negative_hits", hn},
                  {"missed", outcome.missed}};
  if (!kinds.empty()) line["eval"]["false_positives_by_kind"] = kinds;
  return line;
}

// A video (or any seekable source) with a video labels file: recall on near, fully visible
// doors and false positives per frame by distractor; --out, --save-dir, --save-every and
// --max-frames (labelled frames) as for images.
int RunVideoEval(const EvalArgs& o, const Config& config) {
  std::string error;
  WorkControl control;
  auto set = LoadVideoSet(o.source, o.labels_dir, o.frame_fit, o.frames_first, o.frames_last,
                          control, &error);
  if (!set) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  for (const std::string& p : set->problems) std::cerr << "lintel: " << p << "\n";
  if (o.max_frames >= 0 && int(set->items.size()) > o.max_frames)
    set->items.resize(size_t(o.max_frames));
  EvalOutputs outputs;
  if (!outputs.Open(o.out, o.save_dir, o.save_every)) return kExitCannotOpen;
  InstallInterruptHandlers();
  const EvalRules rules{o.min_iou, o.hard_negative_iou};
  std::vector<ItemOutcome> outcomes;
  std::vector<int> item_index;
  std::vector<size_t> pictures;  // drawn once the frames are read again
  Progress progress(int(set->items.size()), !o.quiet);
  for (size_t i = 0; i < set->items.size() && !InterruptRequested(); ++i) {
    const LabelledItem& item = set->items[i];
    FrameResult result;
    ItemOutcome outcome = EvaluateItem(item, config.detector, rules, &result);
    outputs.Line(ItemLine(result, o.source, item.source_index, item, outcome));
    if (outputs.WantsPicture(int(i))) pictures.push_back(i);
    outcomes.push_back(std::move(outcome));
    item_index.push_back(int(i));
    progress.Update(int(outcomes.size()));
  }
  progress.Finish(int(outcomes.size()));
  if (!pictures.empty() && !InterruptRequested()) {
    // The set keeps only the detector's grey working images: the frames are decoded again,
    // in order, for the composites.
    if (auto source = OpenSourceSaying(o.source, o.sim, config)) {
      size_t next = 0;
      while (next < pictures.size()) {
        const FrameRead r = source->Read();
        if (r.status != FrameRead::Status::kFrame) break;
        const LabelledItem& item = set->items[pictures[next]];
        if (r.index < item.source_index) continue;
        const CameraFrame camera = ToCameraFrame(r.image, o.frame_fit);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06d.png", item.source_index);
        outputs.Picture(name, DrawVideoEval(camera.image, item, outcomes[pictures[next]]));
        ++next;
      }
    }
  }
  if (InterruptRequested()) {
    outputs.Abandon();
    return kExitInterrupted;
  }
  const SetMetrics m = Summarise(std::move(outcomes), std::move(item_index));
  std::printf("%s, labels %s, frames %d-%s\n", o.source.c_str(), o.labels_dir.c_str(),
              o.frames_first, o.frames_last < 0 ? "end" : std::to_string(o.frames_last).c_str());
  const int code = ReportSet(o, config, m, "frame");
  std::printf(
      "(doors: near and fully visible; match: IoU >= %.2f with a labelled door, one detection per "
      "door, "
      "a match on a far or partial door counts neither way; a false positive is grouped with the "
      "distractor it overlaps with IoU >= %.2f)\n",
      o.min_iou, o.hard_negative_iou);
  if (!outputs.Finish()) return kExitCannotOpen;
  if (code != kExitOk) return code;
  return set->problems.empty() ? kExitOk : kExitPartial;
}

// Stills (a stills labels file with its images folder): scored as video frames are.
int RunStillsEval(const EvalArgs& o, const Config& config) {
  std::string error;
  WorkControl control;
  auto set = LoadStillsSet(o.stills_file, o.images_dir, o.frame_fit, control, &error);
  if (!set) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  for (const std::string& p : set->problems) std::cerr << "lintel: " << p << "\n";
  if (o.max_frames >= 0 && int(set->items.size()) > o.max_frames)
    set->items.resize(size_t(o.max_frames));
  EvalOutputs outputs;
  if (!outputs.Open(o.out, o.save_dir, o.save_every)) return kExitCannotOpen;
  InstallInterruptHandlers();
  const EvalRules rules{o.min_iou, o.hard_negative_iou};
  std::vector<ItemOutcome> outcomes;
  std::vector<int> item_index;
  Progress progress(int(set->items.size()), !o.quiet);
  for (size_t i = 0; i < set->items.size() && !InterruptRequested(); ++i) {
    const LabelledItem& item = set->items[i];
    FrameResult result;
    ItemOutcome outcome = EvaluateItem(item, config.detector, rules, &result);
    outputs.Line(ItemLine(result, item.path, int(i), item, outcome));
    if (outputs.WantsPicture(int(i))) {
      // The upright image the labels are drawn on, at camera size.
      const auto stills = LoadStillsLabels(o.stills_file, &error);
      const cv::Mat stored = ReadImageFile(item.path, &error);
      if (stills && !stored.empty()) {
        const CameraFrame camera =
            ToCameraFrame(UprightStill(stored, (*stills)[size_t(item.source_index)]), o.frame_fit);
        outputs.Picture(fs::path(item.name).stem().string() + ".png",
                        DrawVideoEval(camera.image, item, outcome));
      }
    }
    outcomes.push_back(std::move(outcome));
    item_index.push_back(int(i));
    progress.Update(int(outcomes.size()));
  }
  progress.Finish(int(outcomes.size()));
  if (InterruptRequested()) {
    outputs.Abandon();
    return kExitInterrupted;
  }
  const SetMetrics m = Summarise(std::move(outcomes), std::move(item_index));
  std::printf("%s, images %s\n", o.stills_file.c_str(), o.images_dir.c_str());
  const int code = ReportSet(o, config, m, "image");
  std::printf(
      "(doors: near and fully visible; match: IoU >= %.2f with a labelled door, one detection per "
      "door, a match on a far or partial door counts neither way)\n",
      o.min_iou);
  if (!outputs.Finish()) return kExitCannotOpen;
  if (code != kExitOk) return code;
  return set->problems.empty() ? kExitOk : kExitPartial;
}

// A suite: one row per building, the worst building and the pooled figures.
int RunSuiteEval(const EvalArgs& o, const Config& config) {
  std::string error;
  const auto suite = LoadSuite(o.suite_file, &error);
  if (!suite) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  if (!o.leave_out.empty()) {
    const auto b = suite->Buildings();
    if (std::find(b.begin(), b.end(), o.leave_out) == b.end()) {
      std::string list;
      for (const std::string& x : b) list += (list.empty() ? "" : ", ") + x;
      std::cerr << "lintel: --leave-out " << o.leave_out << ": not a building of " << o.suite_file
                << " (" << list << ")\n";
      return kExitUsage;
    }
  }
  const SuiteData data = LoadSuiteData(*suite, o.frame_fit, {});
  for (const std::string& s : data.skipped) std::fprintf(stderr, "lintel: %s\n", s.c_str());
  for (const std::string& p : data.problems) std::fprintf(stderr, "lintel: %s\n", p.c_str());
  if (data.sets.empty()) {
    std::cerr << "lintel: " << o.suite_file << ": no set could be loaded here\n";
    return kExitCannotOpen;
  }
  const EvalRules rules{o.min_iou, o.hard_negative_iou};
  std::vector<std::string> only;
  if (!o.leave_out.empty()) only.push_back(o.leave_out);
  const SuiteMetrics m = EvaluateSuite(data, config.detector, rules, only);
  std::printf("%-16s %6s %6s %8s %9s %8s %10s\n", "building", "items", "doors", "recall",
              "precision", "FP/item", "best F1");
  auto row = [](const std::string& name, const SetMetrics& s) {
    std::printf("%-16s %6d %6d %8.3f %9.3f %8.3f %10.3f\n", name.c_str(), s.items, s.doors,
                s.Recall(), s.Precision(), s.FalsePositivesPerItem(), s.best.f1);
  };
  nlohmann::json summary = {{"suite", o.suite_file}, {"buildings", nlohmann::json::object()}};
  for (const auto& [b, s] : m.buildings) {
    row(b, s);
    summary["buildings"][b] = MetricsJson(s);
  }
  if (m.buildings.size() > 1) row("pooled", m.pooled);
  std::printf("worst building: %s by recall, %s by false positives per item\n",
              m.worst_recall.c_str(), m.worst_false_positives.c_str());
  for (const std::string& s : data.skipped) std::printf("%s\n", s.c_str());
  summary["pooled"] = MetricsJson(m.pooled);
  summary["worst_recall"] = m.worst_recall;
  summary["worst_false_positives"] = m.worst_false_positives;
  summary["skipped"] = data.skipped;
  if (!o.summary_file.empty() && !WriteSummary(o.summary_file, summary)) return kExitCannotOpen;
  return data.skipped.empty() ? kExitOk : kExitPartial;
}

}  // namespace

int RunEval(const EvalArgs& o, const Config& config) {
  std::string error;
  if (!o.summary_file.empty() && !CanWriteOutput(o.summary_file, &error)) {
    std::cerr << "lintel: --summary " << error << "; nothing was evaluated\n";
    return kExitCannotOpen;
  }
  if (!o.suite_file.empty()) return RunSuiteEval(o, config);
  if (!o.stills_file.empty()) return RunStillsEval(o, config);
  std::error_code labels_ec;
  if (o.images_dir.empty() && !o.labels_dir.empty() && fs::is_regular_file(o.labels_dir, labels_ec))
    return RunVideoEval(o, config);
  if (o.images_dir.empty()) return RunSimEval(o, config);
  const std::vector<std::string> images = ListImages(o.images_dir);
  if (images.empty()) {
    std::cerr << "lintel: " << o.images_dir << ": no images found\n";
    return kExitCannotOpen;
  }
  EvalOutputs outputs;
  if (!outputs.Open(o.out, o.save_dir, o.save_every)) return kExitCannotOpen;
  InstallInterruptHandlers();
  Progress progress(static_cast<int>(images.size()), !o.quiet);
  const EvalRules rules{o.min_iou, o.hard_negative_iou};
  // Scored through the same functions as the GUI's metrics panel and the tuner.
  std::vector<ItemOutcome> outcomes;
  std::vector<int> item_index;
  int problems = 0, done = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    if (InterruptRequested()) break;
    const std::string& path = images[i];
    error.clear();
    const auto item = LoadImageItem(path, o.labels_dir, o.frame_fit, static_cast<int>(i), &error);
    if (!item) {
      std::cerr << "\nlintel: " << error << " (image skipped)\n";
      ++problems;
      continue;
    }
    FrameResult result;
    ItemOutcome outcome = EvaluateItem(*item, config.detector, rules, &result);
    std::vector<cv::Rect2f> detections;
    for (const DetectionOutcome& d : outcome.detections) detections.push_back(d.box);
    if (outputs.WantsPicture(done)) {
      const CameraFrame camera = ToCameraFrame(ReadImageFile(path, &error), o.frame_fit);
      outputs.Picture(fs::path(path).stem().string() + ".png",
                      EvalImage(camera.image, item->scale, item->labels, detections, o.min_iou));
    }
    outputs.Line(ItemLine(result, path, done, *item, outcome));
    outcomes.push_back(std::move(outcome));
    item_index.push_back(static_cast<int>(i));
    progress.Update(++done);
  }
  progress.Finish(done);
  if (InterruptRequested()) {
    outputs.Abandon();
    return kExitInterrupted;
  }
  const SetMetrics m = Summarise(std::move(outcomes), std::move(item_index));
  const int code = ReportSet(o, config, m, "image");
  std::printf(
      "(match: IoU >= %.2f with a class-0 box, one detection per door; hard negative: "
      "an unmatched detection with IoU >= %.2f on a class 2 or 3 box)\n",
      o.min_iou, o.hard_negative_iou);
  if (!outputs.Finish()) return kExitCannotOpen;
  if (code != kExitOk) return code;
  return problems ? kExitPartial : kExitOk;
}

bool WriteSummary(const std::string& path, const nlohmann::json& summary) {
  std::string error;
  if (!WriteFileAtomically(path, JsonText(summary, 2) + "\n", &error)) {
    std::cerr << "lintel: " << error << "\n";
    return false;
  }
  return true;
}

}  // namespace lintel
