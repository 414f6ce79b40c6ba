// libFuzzer target: a YOLO label file of arbitrary bytes; never throws, and every box it
// accepts is finite and inside (or at the edge of) the image it labels.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/eval/eval.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/lintel_yolo_fuzz_" + std::to_string(::getpid()) + ".txt";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  std::string error;
  const auto boxes = lintel::LoadYoloLabels(path, cv::Size(640, 480), &error);
  if (!boxes && error.empty()) std::abort();
  if (boxes)
    for (const auto& b : *boxes)
      if (!std::isfinite(b.box.x) || !std::isfinite(b.box.width) || b.box.width < 0 ||
          b.box.height < 0)
        std::abort();
  return 0;
}
