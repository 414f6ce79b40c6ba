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
struct TooDeep {};
}  // namespace

std::optional<json> ParseJsonStrict(std::string_view text, std::string* error) {
  // One set of keys per open object; a key seen twice in the same object stops the parse.
  std::vector<std::set<std::string>> keys;
  json::parser_callback_t check = [&keys](int depth, json::parse_event_t event, json& parsed) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth)
      throw TooDeep{};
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
  } catch (const TooDeep&) {
    *error = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels; not read";
  } catch (const json::parse_error& e) {
    *error = "not valid JSON at " + LineColumnAt(text, e.byte ? e.byte - 1 : 0);
  } catch (const json::exception& e) {  // out_of_range 406: a number that overflows a double
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    *error = "not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
  }
  return std::nullopt;
}

std::optional<long long> JsonInt(const json& j, long long lo, long long hi) {
  if (j.is_number_unsigned()) {
    const auto v = j.get<unsigned long long>();
    if (hi < 0 || v > static_cast<unsigned long long>(hi)) return std::nullopt;
    const auto s = static_cast<long long>(v);
    return s >= lo ? std::optional<long long>(s) : std::nullopt;
  }
  if (!j.is_number_integer()) return std::nullopt;
  const auto v = j.get<long long>();
  return v >= lo && v <= hi ? std::optional<long long>(v) : std::nullopt;
}

std::string ReadingError(const std::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0) {
    const size_t close = what.find("] ");
    if (close != std::string::npos) what = what.substr(close + 2);
    // type must be number, but is string
    if (what.rfind("type must be ", 0) == 0) {
      const size_t but = what.find(", but is ");
      if (but != std::string::npos)
        return "expected " + std::string(what.substr(13, 1) == "o" ? "an " : "a ") +
               what.substr(13, but - 13) + ", got " +
               (what.substr(but + 9, 1) == "o" || what.substr(but + 9, 1) == "a" ? "an " : "a ") +
               what.substr(but + 9);
    }
    // key 'row' not found
    if (what.rfind("key '", 0) == 0 && what.find("' not found") != std::string::npos)
      return "missing \"" + what.substr(5, what.find("' not found") - 5) + "\"";
    if (what.rfind("array index ", 0) == 0) return "a list is too short (" + what + ")";
    if (what.rfind("cannot use ", 0) == 0) return "a value of the wrong kind (" + what + ")";
  }
  return what;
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
