lintel_add_test(lintel_sources_tests
  SOURCES frame_cache_test.cc frame_source_test.cc
  DEPS lintel_sources lintel_test_support opencv_imgcodecs opencv_videoio)
