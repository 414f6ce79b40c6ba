// Strict, bounded JSON reading for every file that comes from outside.
#include "core/util/json_read.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <vector>

namespace lintel {

using nlohmann::json;

std::string LineColumnAt(std::string_view text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

namespace {
struct DuplicateKey {
  std::string key;
};
}  // namespace

std::optional<json> ParseJsonStrict(std::string_view text, std::string* error) {
  // One set of keys per open object; a key seen twice in the same object stops the parse.
  std::vector<std::set<std::string>> keys;
  json::parser_callback_t check = [&keys](int /*depth*/, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second)
      throw DuplicateKey{parsed.get<std::string>()};
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), check);
  } catch (const DuplicateKey& d) {
    *error = "the key \"" + d.key + "\" is given twice in one object";
  } catch (const json::parse_error& e) {
    *error = "not valid JSON at " + LineColumnAt(text, e.byte ? e.byte - 1 : 0);
  } catch (const json::exception& e) {  // out_of_range 406: a number that overflows a double
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    *error = "not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
  }
  return std::nullopt;
}

bool ReadFileBounded(const std::string& path, size_t max_bytes, std::string* text,
                     std::string* error, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    *error = path + ": is a directory";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open " + what + ": " + std::strerror(errno);
    return false;
  }
  text->clear();
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text->append(buf, size_t(in.gcount()));
    if (text->size() > max_bytes) {
      *error = path + ": larger than " + std::to_string(max_bytes >> 20) + " MiB; not read";
      return false;
    }
  }
  if (in.bad()) {
    *error = path + ": read error";
    return false;
  }
  return true;
}

}  // namespace lintel
