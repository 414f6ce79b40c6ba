lintel_add_test(lintel_runner_tests
  SOURCES runner_test.cc
  DEPS lintel_core lintel_test_support opencv_imgcodecs opencv_videoio)
add_dependencies(lintel_runner_tests lintel)

lintel_add_test(lintel_cli_tests
  SOURCES cli_test.cc
  DEPS lintel_cli)

# calibrate --capture over ptys: real time, about 10 s.
lintel_add_test(lintel_capture_tests SERIAL
  SOURCES capture_test.cc
  DEPS lintel_core lintel_test_support opencv_imgcodecs)
add_dependencies(lintel_capture_tests lintel)

# Issue 29's data defects through the real binary.
lintel_add_test(lintel_bad_input_tests
  SOURCES bad_input_test.cc
  DEPS lintel_core lintel_test_support opencv_imgcodecs opencv_videoio)
add_dependencies(lintel_bad_input_tests lintel)
