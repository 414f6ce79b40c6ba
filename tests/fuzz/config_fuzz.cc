// libFuzzer target: the config reader on arbitrary text. It must never throw (an exception
// here would be exit 70 for a user's typo), and a config it accepts must write and read back.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/config/config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lintel::ConfigLoad load = lintel::ParseConfig(text, "fuzz.json", lintel::Config{});
  if (load.config.has_value() == !load.errors.empty()) std::abort();  // one or the other
  if (load.config) {
    const lintel::ConfigLoad again =
        lintel::ParseConfig(lintel::ConfigToJson(*load.config), "again.json", lintel::Config{});
    if (!again.config) std::abort();  // what we write, we read
  }
  return 0;
}
