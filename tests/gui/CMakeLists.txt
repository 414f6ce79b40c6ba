# QtTest on the offscreen platform, each executable one ctest test. Every one may run the
# real binary (LINTEL_BINARY_PATH) and read the fixtures.
function(lintel_add_gui_test name timeout)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE lintel_gui lintel_test_support lintel_test_support_qt Qt6::Test opencv_imgcodecs opencv_videoio)
  target_compile_definitions(${name} PRIVATE LINTEL_BINARY_PATH="$<TARGET_FILE:lintel>"
                             LINTEL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
  lintel_set_common(${name})
  add_dependencies(${name} lintel)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false")
endfunction()

# The real main window, its worker thread and the runner.
lintel_add_gui_test(lintel_gui_tests 300 main_window_test.cc)
# The device panels against the simulated controller and glove on pseudo-terminals.
lintel_add_gui_test(lintel_devices_gui_tests 120 devices_window_test.cc)
# Run mode: the runner followed live, a recording stepped through.
lintel_add_gui_test(lintel_run_gui_tests 180 run_window_test.cc)
# The metrics panel against `eval`, its restart on a parameter change, and the tune dialog.
lintel_add_gui_test(lintel_metrics_gui_tests 300 metrics_panel_test.cc)
# The labelling mode: real mouse events on the panes, undo, save and reload, YOLO for folders.
lintel_add_gui_test(lintel_label_gui_tests 180 label_mode_test.cc)
# The rig over ptys: calibration captured from laser pairs, the laser pairs mode.
lintel_add_gui_test(lintel_rig_gui_tests 240 rig_test.cc)
# First-start geometry on a 1024x700 laptop screen (the offscreen platform's screen from a file).
lintel_add_gui_test(lintel_small_screen_gui_tests 120 small_screen_test.cc)
lintel_add_gui_test(lintel_frame_requests_tests 60 frame_requests_test.cc)
set_tests_properties(lintel_small_screen_gui_tests PROPERTIES ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/small_screen.json;QT_LOGGING_RULES=qt.qpa.*=false")
