# util: small Qt-free helpers every other target may use (reading outside JSON, atomic files).
lintel_add_library(lintel_util
  SOURCES atomic_file.cpp background_worker.cpp file_lock.cpp guarded.cpp json_read.cpp utf8.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json Threads::Threads)
