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

// The JSON value of `text`, or nullopt with *error ("line 3, column 7: ..."; no origin).
std::optional<nlohmann::json> ParseJsonStrict(std::string_view text, std::string* error);

// Reads at most `max_bytes` of `path` into *text; false with *error ("PATH: ...") when it
// cannot be opened, is a directory, or is larger.
// `what` names the file in the message ("PATH: cannot open scene file: No such file ...").
bool ReadFileBounded(const std::string& path, size_t max_bytes, std::string* text,
                     std::string* error, const std::string& what = "file");

// "line L, column C" of byte offset `byte` in `text` (both counted from 1).
std::string LineColumnAt(std::string_view text, size_t byte);

}  // namespace lintel
