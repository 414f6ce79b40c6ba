# protocol: the controller and glove byte protocols, pure functions over bytes.
lintel_add_library(lintel_protocol SOURCES controller_protocol.cpp glove_protocol.cpp)
