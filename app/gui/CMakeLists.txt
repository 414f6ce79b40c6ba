# gui: the tuning bench (Qt 6 Widgets and Charts).
lintel_add_library(lintel_gui
  SOURCES bookmarks_snapshots.cpp calibration_page.cpp camera_panel.cpp controller_panel.cpp
          devices_window.cpp export_dialog.cpp glove_editor.cpp gui_main.cpp gui_scripts.cpp
          label_mode.cpp
          main_window.cpp main_window_layout.cpp main_window_menus.cpp main_window_presets.cpp
          main_window_rig.cpp main_window_transport.cpp frame_requests.cpp metrics_engine.cpp
          metrics_panel.cpp packet_console.cpp panes.cpp pipeline_worker.cpp port_picker.cpp
          rig_pairs.cpp run_window.cpp screen_fit.cpp speech_panel.cpp stop_banner.cpp tune_dialog.cpp
  PUBLIC_DEPS lintel_cli lintel_devices_qt lintel_widgets lintel_resources lintel_calibration Qt6::Widgets
              Qt6::Charts)
set_target_properties(lintel_gui PROPERTIES AUTOMOC ON)
target_compile_definitions(lintel_gui PRIVATE LINTEL_VERSION="${PROJECT_VERSION}")
