// Atomic file replacement: a reader sees the old file or the new one, never a torn one.
#pragma once

#include <string>
#include <string_view>

namespace lintel {

// Writes `contents` to a temporary file beside `path`, fsyncs it, renames it over `path` and
// fsyncs the directory. Returns false with *error set (and `path` untouched) on failure.
bool WriteFileAtomically(const std::string& path, std::string_view contents, std::string* error);

}  // namespace lintel
