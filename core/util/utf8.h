// Text from outside (file names above all) on its way into JSON, which must be UTF-8: a name
// with other bytes ("\xff.jpg" on a Latin-1 disk) is written with those bytes escaped, so
// that writing a result never fails on it and a person can still read which file it was.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace lintel {

bool IsValidUtf8(std::string_view s);
// `s` with every byte that is not part of a valid UTF-8 sequence written as \xNN.
std::string Utf8Safe(std::string_view s);
// The JSON text of `j` (indent as nlohmann's dump): any invalid UTF-8 left in a string is
// replaced (U+FFFD) rather than thrown, so no output is lost to one odd byte.
std::string JsonText(const nlohmann::json& j, int indent = -1);

}  // namespace lintel
