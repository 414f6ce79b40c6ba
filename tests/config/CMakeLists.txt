lintel_add_test(lintel_config_tests
  SOURCES config_test.cc devices_config_test.cc
  DEPS lintel_config lintel_test_support)
