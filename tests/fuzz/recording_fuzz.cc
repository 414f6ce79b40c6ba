// libFuzzer target: a recording of arbitrary bytes after a valid magic line; opening and
// reading it never throws, and a damaged one always says where.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/record/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/lintel_rec_fuzz_" + std::to_string(::getpid()) + ".rec";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "LINTELREC 2\n";
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  std::string error;
  auto reader = lintel::loop::RecordingReader::Open(path, &error);
  if (!reader) {
    if (error.empty()) std::abort();
    return 0;
  }
  for (int i = 0; i < 100000 && reader->Next(&error);) ++i;
  return 0;
}
