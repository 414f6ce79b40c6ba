// Render speed of the synthetic world, single-threaded: each built-in scene with the laser
// off and on, with and without ground truth. Frames are taken across the whole path.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "core/sim/scene_json.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace {

void BM_Render(benchmark::State& state, const std::string& scene, bool laser, bool truth) {
  cv::setNumThreads(1);
  std::string error;
  auto source = OpenSimSource("sim:" + scene, {}, &error);
  if (!source) {
    state.SkipWithError(error.c_str());
    return;
  }
  sim::FrameTruth t;
  int frame = 0;
  for (auto _ : state) {
    cv::Mat img = source->RenderFrame(frame, laser, truth ? &t : nullptr);
    benchmark::DoNotOptimize(img.data);
    frame = (frame + 7) % source->FrameCount();
  }
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  for (const std::string& name : sim::BuiltinSceneNames()) {
    benchmark::RegisterBenchmark(("BM_Render/" + name).c_str(), BM_Render, name, false, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Render/" + name + "/laser+truth").c_str(), BM_Render, name,
                                 true, true)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace
}  // namespace lintel
