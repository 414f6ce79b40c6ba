# devices: the controller and glove clients over a byte Transport (POSIX serial), their safety
# limits, glove patterns and finding a serial port by its USB identity.
lintel_add_library(lintel_devices
  SOURCES controller.cpp glove.cpp glove_patterns.cpp serial_lookup.cpp
  PUBLIC_DEPS lintel_protocol)
