lintel_add_test(lintel_params_tests
  SOURCES param_table_test.cc
  DEPS lintel_params)
