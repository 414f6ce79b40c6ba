lintel_add_test(lintel_record_tests
  SOURCES recording_test.cc
  DEPS lintel_record lintel_sources lintel_test_support)
