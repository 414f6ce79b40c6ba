// The one exception type for broken invariants; expected failures are values instead.
#pragma once

#include <stdexcept>
#include <string>

namespace lintel {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace lintel
