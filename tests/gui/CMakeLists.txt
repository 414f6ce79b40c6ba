# QtTest on the offscreen platform: the real main window, its worker thread and the runner.
add_executable(lintel_gui_tests main_window_test.cc ../core/test_scenes.cc)
set_target_properties(lintel_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(lintel_gui_tests PRIVATE lintel_gui_lib Qt6::Test opencv_imgcodecs opencv_videoio)
target_compile_definitions(lintel_gui_tests PRIVATE LINTEL_BINARY_PATH="$<TARGET_FILE:lintel>")
lintel_set_common(lintel_gui_tests)
add_dependencies(lintel_gui_tests lintel)
add_test(NAME lintel_gui_tests COMMAND lintel_gui_tests)
set_tests_properties(lintel_gui_tests PROPERTIES TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false")

# The device panels against the simulated controller and glove on pseudo-terminals.
add_executable(lintel_devices_gui_tests devices_window_test.cc)
set_target_properties(lintel_devices_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(lintel_devices_gui_tests PRIVATE lintel_gui_lib Qt6::Test)
target_compile_definitions(lintel_devices_gui_tests PRIVATE LINTEL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
lintel_set_common(lintel_devices_gui_tests)
add_test(NAME lintel_devices_gui_tests COMMAND lintel_devices_gui_tests)
set_tests_properties(lintel_devices_gui_tests PROPERTIES TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false")

# Run mode: the runner followed live, a recording stepped through.
add_executable(lintel_run_gui_tests run_window_test.cc)
set_target_properties(lintel_run_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(lintel_run_gui_tests PRIVATE lintel_gui_lib Qt6::Test)
target_compile_definitions(lintel_run_gui_tests PRIVATE LINTEL_BINARY_PATH="$<TARGET_FILE:lintel>")
lintel_set_common(lintel_run_gui_tests)
add_dependencies(lintel_run_gui_tests lintel)
add_test(NAME lintel_run_gui_tests COMMAND lintel_run_gui_tests)
set_tests_properties(lintel_run_gui_tests PROPERTIES TIMEOUT 180
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false")
