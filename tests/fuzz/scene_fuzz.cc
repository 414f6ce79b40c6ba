// libFuzzer target: the scene reader on arbitrary text; never throws, and an accepted scene
// writes and reads back.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/sim/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lintel::sim::SceneLoad load = lintel::sim::ParseScene(text, "fuzz.json");
  if (load.scene.has_value() == !load.errors.empty()) std::abort();
  if (load.scene &&
      !lintel::sim::ParseScene(lintel::sim::SceneToJson(*load.scene), "again.json").scene)
    std::abort();
  return 0;
}
