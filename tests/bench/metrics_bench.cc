// How long the metrics panel takes to recompute a whole labelled set after a slider move,
// and how long one tuner evaluation takes: EvaluateSet over the set, items in parallel as
// in the GUI (cv::parallel_for_ over the machine's cores).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/metrics/set_metrics.h"
#include "core/params/param_table.h"

namespace lintel {
namespace {

void BM_EvaluateSimCorridor(benchmark::State& state) {
  std::string error;
  static const auto set = LoadSimSet("sim:corridor", {}, -1, 1, {}, &error);
  const DetectorParams p = MakePreset(Preset::kDefault);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateSet(*set, p, {}).true_positives);
  state.counters["frames"] = static_cast<double>(set->items.size());
}
BENCHMARK(BM_EvaluateSimCorridor)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EvaluateDoorPhotos(benchmark::State& state) {
  const std::string dir = LINTEL_SHARED_DATA_DIR "/doors";
  if (!std::filesystem::exists(dir + "/images")) {
    state.SkipWithError("SKIPPED: ../shared/data/doors not found");
    return;
  }
  std::string error;
  static const auto set =
      LoadImageSet(dir + "/images", dir + "/labels", FrameFit::kFit, {}, &error);
  const DetectorParams p = MakePreset(Preset::kDefault);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateSet(*set, p, {}).true_positives);
  state.counters["images"] = static_cast<double>(set->items.size());
}
BENCHMARK(BM_EvaluateDoorPhotos)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace lintel

BENCHMARK_MAIN();
