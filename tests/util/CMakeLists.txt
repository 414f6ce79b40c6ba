# The guarded threads' fault points are tested where each thread lives (the frame grabber, the
# recorder, the device server), and the atomic writers through the config and image files that
# use them: the threads and writers of util, exercised by their users.
lintel_add_test(lintel_util_tests
  SOURCES guarded_test.cc output_safety_test.cc
  DEPS lintel_util lintel_rig lintel_record lintel_sim lintel_sources lintel_config
       lintel_test_support opencv_imgcodecs)
