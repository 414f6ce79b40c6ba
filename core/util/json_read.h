// Reading JSON that comes from outside (config, scene, bookmarks, samples, recordings): the
// size is bounded, every parser error (syntax, number overflow such as 1e309) becomes a message
// with line and column, and a key given twice in one object is an error, not "last one wins".
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace lintel {

// Files we read whole are small; anything larger (or /dev/zero) is refused, not read forever.
inline constexpr size_t kMaxJsonFileBytes = 16u << 20;  // 16 MiB
// Nesting deeper than this is refused while parsing, before a tree is built: ours need about
// 6 levels, and nlohmann::json copies and compares trees recursively, so 300,000 brackets
// would overflow the stack of whatever handled the value.
inline constexpr int kMaxJsonDepth = 64;

// The JSON value of `text`, or nullopt with *error ("line 3, column 7: ..."; no origin): bad
// syntax, a number that overflows, a key twice in one object, nesting over kMaxJsonDepth.
std::optional<nlohmann::json> ParseJsonStrict(std::string_view text, std::string* error);

// Reads at most `max_bytes` of `path` into *text; false with *error ("PATH: ...") when it
// cannot be opened, is a directory, or is larger.
// `what` names the file in the message ("PATH: cannot open scene file: No such file ...").
bool ReadFileBounded(const std::string& path, size_t max_bytes, std::string* text,
                     std::string* error, const std::string& what = "file");

// A whole number in [lo, hi], or nullopt: not an integer, or outside (4294967296 is not
// frame 0, as nlohmann's get<int>() would make it).
std::optional<long long> JsonInt(const nlohmann::json& j, long long lo, long long hi);

// An exception met while reading fields (nlohmann's "[json.exception.type_error.302] type must
// be number, but is string", or any other) in words for the person who wrote the file:
// "expected a number, got a string", "missing \"row\"".
std::string ReadingError(const std::exception& e);

// "line L, column C" of byte offset `byte` in `text` (both counted from 1).
std::string LineColumnAt(std::string_view text, size_t byte);

}  // namespace lintel
