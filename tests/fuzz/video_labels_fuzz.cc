// libFuzzer target: the video labels reader on arbitrary text; never throws, always says which
// line is wrong, and what it accepts it writes and reads back the same.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/eval/video_labels.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto labels = lintel::ParseVideoLabels(text, "fuzz.jsonl", &error);
  if (!labels) {
    if (error.rfind("fuzz.jsonl:", 0) != 0) std::abort();  // the line is always named
    return 0;
  }
  const auto again = lintel::ParseVideoLabels(lintel::VideoLabelsToJsonl(*labels), "again", &error);
  if (!again || again->size() != labels->size()) std::abort();
  for (size_t i = 0; i < labels->size(); ++i)
    if ((*again)[i].frame != (*labels)[i].frame ||
        (*again)[i].doors.size() != (*labels)[i].doors.size())
      std::abort();
  return 0;
}
