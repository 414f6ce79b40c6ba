# The stripe, the range model and its calibration, the target row and verification, on frames
# of the synthetic world (core/simlab, core/sources) as fixtures.
lintel_add_test(lintel_laser_tests
  SOURCES calibration_test.cc stripe_test.cc target_row_test.cc verify_test.cc
  DEPS lintel_laser lintel_calibration lintel_simlab lintel_sources lintel_test_support)
