// Google Benchmark of the candidate search, whole and per stage, single thread, on real
// frames: ../shared/data/doors resized to fit 640x480 (aspect kept), or the demo corridor
// when that folder is absent.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/detect/pipeline.h"
#include "core/detect/vanishing_point.h"
#include "core/params/param_table.h"
#include "core/sources/camera_frame.h"
#include "core/sources/frame_source.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace {

const std::vector<cv::Mat>& Frames() {
  static const std::vector<cv::Mat> frames = [] {
    std::vector<cv::Mat> out;
    const std::string dir = std::string(LINTEL_SHARED_DATA_DIR) + "/doors/images";
    if (std::filesystem::is_directory(dir)) {
      for (const std::string& path : ListImages(dir)) {
        const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
        if (!img.empty()) out.push_back(ToCameraFrame(img, FrameFit::kFit).image);
      }
      std::fprintf(stderr, "lintel_bench: %zu frames from %s\n", out.size(), dir.c_str());
    } else {
      std::fprintf(stderr,
                   "lintel_bench: %s not found; SKIPPING real frames, using sim:corridor "
                   "instead\n",
                   dir.c_str());
      std::string error;
      auto sim = OpenSimSource("sim:corridor", {}, &error);
      for (int i = 0; i < sim->FrameCount(); i += 4)
        out.push_back(sim->RenderFrame(i, false, nullptr));
    }
    return out;
  }();
  return frames;
}

void BM_Pipeline(benchmark::State& state, Preset preset) {
  cv::setNumThreads(1);
  const DetectorParams params = MakePreset(preset);
  const auto& frames = Frames();
  std::map<std::string, double> stage_ms;
  size_t i = 0, n = 0;
  for (auto _ : state) {
    const FrameResult r = DetectDoorways(frames[i++ % frames.size()], params);
    for (const StageTime& t : r.timings) stage_ms[t.stage] += t.ms;
    ++n;
    benchmark::DoNotOptimize(r.doors.data());
  }
  // Mean per-stage time from the pipeline's own timers, as counters (ms per frame).
  for (const auto& [stage, ms] : stage_ms) state.counters[stage + "_ms"] = ms / double(n);
  state.SetItemsProcessed(static_cast<int64_t>(n));
}

BENCHMARK_CAPTURE(BM_Pipeline, thesis, Preset::kThesis)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_Pipeline, default, Preset::kDefault)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// Per-frame median: each iteration runs the whole set once and reports the median frame.
void BM_PerFrameMedian(benchmark::State& state, Preset preset) {
  cv::setNumThreads(1);
  const DetectorParams params = MakePreset(preset);
  const auto& frames = Frames();
  std::vector<double> ms;
  for (auto _ : state) {
    ms.clear();
    for (const cv::Mat& f : frames) ms.push_back(DetectDoorways(f, params).total_ms);
  }
  std::nth_element(ms.begin(), ms.begin() + static_cast<long>(ms.size() / 2), ms.end());
  state.counters["median_frame_ms"] = ms[ms.size() / 2];
}
BENCHMARK_CAPTURE(BM_PerFrameMedian, thesis, Preset::kThesis)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PerFrameMedian, default, Preset::kDefault)->Unit(benchmark::kMillisecond);

// The loop's vanishing point, from one frame's lintel-stage segments (the search itself is not
// timed here): per frame of the same set.
void BM_VanishingPoint(benchmark::State& state) {
  const DetectorParams params = MakePreset(Preset::kDefault);
  std::vector<FrameResult> results;
  for (const cv::Mat& f : Frames()) results.push_back(DetectDoorways(f, params));
  size_t i = 0;
  for (auto _ : state) {
    const FrameResult& r = results[i++ % results.size()];
    benchmark::DoNotOptimize(FindVanishingPoint(r.merged_horizontal, r.working.size()));
  }
}
BENCHMARK(BM_VanishingPoint)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lintel

BENCHMARK_MAIN();
