# devices: the controller and glove clients over a byte Transport (POSIX serial), their safety
# limits, glove patterns and the devices' config.
lintel_add_library(lintel_devices
  SOURCES controller.cpp devices_config.cpp glove.cpp glove_patterns.cpp serial_lookup.cpp
  PUBLIC_DEPS lintel_protocol lintel_camera
  PRIVATE_DEPS lintel_util nlohmann_json::nlohmann_json)
