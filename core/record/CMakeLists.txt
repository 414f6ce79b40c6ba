# record: what the loop steps on and the recording file that stores it (CRC-checked records).
lintel_add_library(lintel_record
  SOURCES recording.cpp
  PUBLIC_DEPS lintel_util lintel_protocol opencv_core Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_imgcodecs)
