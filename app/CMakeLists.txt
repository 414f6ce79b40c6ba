# app: the `lintel` executable: the headless runner (--no-gui) and the GUI in one binary.
lintel_add_library(lintel_app_lib
  SOURCES calibrate_command.cpp calibrate_capture_command.cpp check_command.cpp cli.cpp eval_command.cpp interrupt.cpp progress.cpp run_command.cpp sheet_command.cpp
          loop_command.cpp replay_command.cpp sim_eval_command.cpp sim_report.cpp
          tune_command.cpp verify_command.cpp
  PUBLIC_DEPS lintel_core lintel_tune lintel_calibration
  PRIVATE_DEPS opencv_imgcodecs)

# The serial links through Qt SerialPort (Qt Core only, no widgets).
lintel_add_library(lintel_devices_qt
  SOURCES devices/device_hub.cpp devices/qt_serial_transport.cpp devices/serial_ports.cpp
  PUBLIC_DEPS lintel_core Qt6::Core Qt6::SerialPort)
set_target_properties(lintel_devices_qt PROPERTIES AUTOMOC ON)

# The tuning bench (Qt 6 Widgets).
lintel_add_library(lintel_gui_lib
  SOURCES gui/bookmarks_snapshots.cpp gui/calibration_page.cpp gui/camera_panel.cpp
          gui/controller_panel.cpp gui/devices_window.cpp gui/export_dialog.cpp gui/glove_editor.cpp gui/gui_main.cpp
          gui/label_mode.cpp gui/main_window.cpp gui/main_window_layout.cpp gui/main_window_rig.cpp gui/metrics_engine.cpp gui/metrics_panel.cpp gui/tune_dialog.cpp
          gui/packet_console.cpp gui/panes.cpp gui/pipeline_worker.cpp
          gui/port_picker.cpp gui/rig_pairs.cpp gui/run_window.cpp
  PUBLIC_DEPS lintel_app_lib lintel_devices_qt lintel_widgets lintel_calibration Qt6::Widgets Qt6::Charts)
set_target_properties(lintel_gui_lib PROPERTIES AUTOMOC ON)
target_compile_definitions(lintel_gui_lib PRIVATE LINTEL_VERSION="${PROJECT_VERSION}")

add_executable(lintel main.cpp)
target_link_libraries(lintel PRIVATE lintel_gui_lib lintel_app_lib lintel_core)
target_compile_definitions(lintel PRIVATE LINTEL_VERSION="${PROJECT_VERSION}")
lintel_set_common(lintel)

# The simulated controller and glove on pseudo-terminals.
add_executable(lintel-sim-devices sim_devices_main.cpp)
target_link_libraries(lintel-sim-devices PRIVATE lintel_sim)
lintel_set_common(lintel-sim-devices)
