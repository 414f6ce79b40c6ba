// `lintel --no-gui run`: the headless runner.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "app/cli/sim_report.h"
#include "core/detect/draw.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/sources/frame_source.h"
#include "core/sources/sim_source.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

namespace lintel {

std::unique_ptr<FrameSource> OpenSourceSaying(const std::string& spec, SourceOptions options,
                                              const Config& config) {
  std::vector<std::string> camera_messages;
  if (config.devices.camera) options.camera = *config.devices.camera;  // format, lock, controls
  options.camera_messages = &camera_messages;
  std::string error;
  std::unique_ptr<FrameSource> source = OpenFrameSource(spec, &error, options);
  for (const auto& m : camera_messages) std::cerr << "lintel: camera: " << m << "\n";
  if (!source) std::cerr << "lintel: " << error << "\n";
  return source;
}

namespace {

// A sim: frame scored against the world's truth: the tally and the line's "eval"; returns the
// frame's readable line.
std::string ScoreAgainstTruth(const SimSource& sim, const FrameResult& result,
                              const CameraFrame& camera, const SimScoreRules& rules,
                              SimEvalSummary* summary, nlohmann::json* line) {
  const auto boxes = DoorBoxesInSource(result, {camera.to_source_x, camera.to_source_y});
  const SimFrameScore score = ScoreSimFrame(boxes, sim.LastTruth(), rules);
  summary->Add(score, sim.LastTruth());
  (*line)["eval"] = {{"doors", score.required},
                     {"true_positives", score.true_positives},
                     {"false_positives", score.false_positives},
                     {"trap_hits", score.trap_hits}};
  return SimFrameLine(sim.LastTruth(), score, boxes);
}

// The thesis's composite of frame `index` into `dir`; false (said) when it cannot be written.
bool SaveComposite(const std::string& dir, int index, const cv::Mat& image,
                   const FrameResult& result) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06d.png", index);
  const std::string path = (std::filesystem::path(dir) / name).string();
  bool saved = false;
  try {
    saved = cv::imwrite(path, DrawComposite(image, result));
  } catch (const cv::Exception&) {
  }
  if (!saved) std::cerr << "\nlintel: " << path << ": cannot write composite\n";
  return saved;
}

// Only a finished run replaces the old files; a failed write or a signal leaves them as they
// were, with this run's lines in .partial. False (said) when a commit failed.
bool CommitOrAbandon(std::initializer_list<OutputFile*> files, bool interrupted) {
  bool written = true;
  for (OutputFile* f : files) {
    if (!f->is_open()) continue;
    std::string error;
    if (interrupted) {  // a signal, or the reader of standard output went away (SIGPIPE)
      const std::string kept = f->Abandon();
      if (kept != "standard output" && kept != f->path())
        std::cerr << "lintel: interrupted: " << f->path()
                  << " left as it was; this run's lines are in " << kept << "\n";
    } else if (!f->Commit(&error)) {
      std::cerr << "lintel: " << error << "\n";
      written = false;
    }
  }
  return written;
}

// --save-dir made if it is not there; false (said) when it cannot be.
bool MakeFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return true;
  std::cerr << "lintel: " << dir << ": cannot create directory: " << ec.message() << "\n";
  return false;
}

// The run's exit: interrupted, composites that could not be written, or the frames' own code.
int RunEnd(bool interrupted, int frames, int unsaved, const std::string& save_dir, int code) {
  if (interrupted) {
    std::cerr << "lintel: interrupted; " << frames << " frames written\n";
    return kExitInterrupted;
  }
  if (unsaved) {
    std::cerr << "lintel: " << unsaved << " composites could not be written to " << save_dir
              << "\n";
    return kExitCannotOpen;
  }
  return code;
}

}  // namespace

int RunDetect(const RunArgs& o, const Config& config) {
  std::string error;
  std::unique_ptr<FrameSource> source = OpenSourceSaying(o.source, o.sim, config);
  if (!source) return kExitCannotOpen;
  if (!o.truth_out.empty() && !dynamic_cast<SimSource*>(source.get())) {
    std::cerr << "lintel: --truth needs a sim: source (" << o.source << " has no ground truth)\n";
    return kExitUsage;
  }
  if (!o.save_dir.empty() && !MakeFolder(o.save_dir)) return kExitCannotOpen;
  // Results go to FILE.partial, renamed over --out only when the run finishes, so an earlier
  // good file is replaced only by a complete one (an interrupted or failed run keeps its lines
  // in .partial). "-", a device or a FIFO is written straight through.
  OutputFile out;
  if (!out.Open(o.out.empty() ? "-" : o.out, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  // A synthetic source is scored against its ground truth; the readable report goes to
  // standard output when the JSON lines go to a file, else to standard error.
  SimSource* sim = dynamic_cast<SimSource*>(source.get());
  std::FILE* report = o.out.empty() || o.out == "-" ? stderr : stdout;
  const SimScoreRules rules{o.min_iou, o.hard_negative_iou};
  SimEvalSummary summary;
  OutputFile truth_file;
  if (!o.truth_out.empty() && !truth_file.Open(o.truth_out, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }

  InstallInterruptHandlers();
  Progress progress(source->FrameCount(), !o.quiet && !sim);
  int exit_code = kExitOk;
  int frames = 0, errors = 0, unsaved = 0;
  while (!InterruptRequested() && (o.max_frames < 0 || frames < o.max_frames) && out.ok() &&
         truth_file.ok()) {
    FrameRead read = source->Read();
    if (read.status == FrameRead::Status::kEnd) break;
    if (read.status == FrameRead::Status::kError) {
      std::cerr << "\nlintel: " << read.error << "\n";
      ++errors;
      exit_code = kExitPartial;
      if (source->CanContinueAfterError()) continue;
      break;
    }
    const CameraFrame camera = ToCameraFrame(read.image, o.frame_fit);
    const FrameResult result = DetectDoorways(camera.image, config.detector);
    nlohmann::json line = FrameResultJson(result, source->Description(), read.index, read.name,
                                          {camera.to_source_x, camera.to_source_y});
    if (sim) {
      const std::string said = ScoreAgainstTruth(*sim, result, camera, rules, &summary, &line);
      if (!o.quiet) std::fprintf(report, "%s\n", said.c_str());
      if (truth_file.is_open())
        truth_file.Write(JsonText(sim::TruthToJson(sim->LastTruth())) + "\n");
    }
    out.Write(JsonText(line) + "\n");
    out.Flush();  // line by line: a follower (or a kill) sees every finished frame
    if (o.save_every > 0 && read.index % o.save_every == 0 &&
        !SaveComposite(o.save_dir, read.index, camera.image, result))
      ++unsaved;
    ++frames;
    progress.Update(frames);
  }
  progress.Finish(frames);
  if (sim && !o.quiet) PrintSimSummary(report, source->Description(), summary, rules);
  const bool interrupted = InterruptRequested();
  if (!CommitOrAbandon({&out, &truth_file}, interrupted)) return kExitCannotOpen;
  if (!o.quiet) {
    std::cerr << "lintel: " << frames << " frames from " << source->Description();
    if (errors) std::cerr << ", " << errors << " unreadable";
    if (!o.out.empty()) std::cerr << " -> " << o.out;
    std::cerr << "\n";
  }
  return RunEnd(interrupted, frames, unsaved, o.save_dir, exit_code);
}

}  // namespace lintel
