# config: the config file (parameters, devices and camera, glove patterns, laser model), read
# strictly, written atomically.
lintel_add_library(lintel_config
  SOURCES config.cpp devices_config.cpp
  PUBLIC_DEPS lintel_params lintel_devices lintel_camera lintel_laser nlohmann_json::nlohmann_json
  PRIVATE_DEPS lintel_detect lintel_util)
