// libFuzzer target: the bookmarks reader on arbitrary text; never throws, always says why.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/eval/bookmarks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto file = lintel::ParseBookmarks(text, "fuzz.json", &error);
  if (!file && error.empty()) std::abort();
  return 0;
}
