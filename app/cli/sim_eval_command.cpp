// `lintel --no-gui eval --source sim:SCENE`: recall, false positives and trap hits against
// the synthetic world's ground truth.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "app/cli/commands.h"
#include "app/cli/eval_outputs.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "app/cli/sim_report.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/metrics/set_metrics.h"
#include "core/sources/sim_source.h"

namespace lintel {

int RunSimEval(const EvalArgs& o, const Config& config) {
  std::string error;
  std::unique_ptr<SimSource> source = OpenSimSource(o.source, o.sim, &error);
  if (!source) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  EvalOutputs outputs;
  if (!outputs.Open(o.out, o.save_dir, o.save_every)) return kExitCannotOpen;
  InstallInterruptHandlers();
  const SimScoreRules rules{o.min_iou, o.hard_negative_iou};
  SimEvalSummary summary;
  std::vector<ItemOutcome> outcomes;  // the same counting as the metrics panel and the tuner
  std::vector<int> item_index;
  const int total =
      o.max_frames >= 0 ? std::min(o.max_frames, source->FrameCount()) : source->FrameCount();
  Progress progress(total, !o.quiet);
  for (int done = 0; done < total && !InterruptRequested(); ++done) {
    const FrameRead read = source->Read();
    if (read.status != FrameRead::Status::kFrame) break;
    const FrameResult result = DetectDoorways(read.image, config.detector);
    const auto boxes = DoorBoxesInSource(result, {});
    const SimFrameScore score = ScoreSimFrame(boxes, source->LastTruth(), rules);
    summary.Add(score, source->LastTruth());
    {
      LabelledItem item;
      item.truth = source->LastTruth();
      std::vector<float> scores;
      for (const DoorCandidate& d : result.doors) scores.push_back(d.score);
      outcomes.push_back(ScoreItem(item, boxes, scores, {o.min_iou, o.hard_negative_iou}));
      item_index.push_back(read.index);
    }
    nlohmann::json line = FrameResultJson(result, source->Description(), read.index, "", {});
    line["eval"] = {{"doors", score.required},
                    {"true_positives", score.true_positives},
                    {"false_positives", score.false_positives},
                    {"trap_hits", score.trap_hits},
                    {"line", SimFrameLine(source->LastTruth(), score, boxes)}};
    outputs.Line(line);
    if (outputs.WantsPicture(read.index)) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%06d.png", read.index);
      outputs.Picture(name, DrawSimTruth(read.image, source->LastTruth(), score, boxes));
    }
    progress.Update(done + 1);
  }
  progress.Finish(summary.frames);
  if (InterruptRequested()) {
    outputs.Abandon();
    return kExitInterrupted;
  }
  PrintSimSummary(stdout, source->Description(), summary, rules);
  const SetMetrics m = Summarise(std::move(outcomes), std::move(item_index));
  std::printf(
      "F1 %.3f at score >= %.2f (score.min); best F1 %.3f at score >= %.2f "
      "(recall %.3f, precision %.3f)\n",
      m.F1(), config.detector.score.min, m.best.f1, m.best.threshold, m.best.recall,
      m.best.precision);
  if (!o.summary_file.empty() && !WriteSummary(o.summary_file, MetricsJson(m))) {
    return kExitCannotOpen;
  }
  return outputs.Finish() ? kExitOk : kExitCannotOpen;
}

}  // namespace lintel
