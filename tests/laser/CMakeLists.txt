lintel_add_test(lintel_laser_tests
  SOURCES calibration_test.cc stripe_test.cc target_row_test.cc verify_test.cc
  DEPS lintel_core lintel_calibration)
