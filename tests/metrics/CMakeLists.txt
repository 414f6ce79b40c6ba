lintel_add_test(lintel_metrics_tests
  SOURCES buildings_test.cc doors_dataset_test.cc suite_test.cc
  DEPS lintel_metrics lintel_test_support opencv_imgcodecs opencv_videoio)
