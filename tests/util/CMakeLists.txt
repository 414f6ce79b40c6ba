# The guarded threads' fault points are tested where each thread lives (the frame grabber, the
# recorder, the device server), the background worker of the bench's four jobs here (its users are
# tested in tests/gui), and the atomic writers through the config and image files that use them.
lintel_add_test(lintel_util_tests
  SOURCES background_worker_test.cc guarded_test.cc output_safety_test.cc
  DEPS lintel_util lintel_rig lintel_record lintel_sim lintel_sources lintel_config
       lintel_test_support opencv_imgcodecs)
