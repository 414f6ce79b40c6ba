# util: small Qt-free helpers every other target may use (reading outside JSON).
lintel_add_library(lintel_util
  SOURCES json_read.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json)
