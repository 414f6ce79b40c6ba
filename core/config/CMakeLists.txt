# config: the config file (parameters, devices, laser model), read strictly, written atomically.
lintel_add_library(lintel_config
  SOURCES config.cpp
  PUBLIC_DEPS lintel_params lintel_devices lintel_laser
  PRIVATE_DEPS lintel_detect lintel_util nlohmann_json::nlohmann_json)
