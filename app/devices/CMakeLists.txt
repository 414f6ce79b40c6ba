# devices: the bench's serial links through Qt SerialPort (Qt Core only, no widgets).
lintel_add_library(lintel_devices_qt
  SOURCES device_hub.cpp qt_serial_transport.cpp serial_ports.cpp
  PUBLIC_DEPS lintel_devices lintel_config Qt6::Core Qt6::SerialPort)
set_target_properties(lintel_devices_qt PROPERTIES AUTOMOC ON)
