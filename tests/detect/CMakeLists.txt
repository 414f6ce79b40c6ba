lintel_add_test(lintel_detect_tests
  SOURCES merge_test.cc stages_test.cc vanishing_point_test.cc
  DEPS lintel_detect lintel_sources lintel_test_support opencv_imgcodecs opencv_imgproc)
