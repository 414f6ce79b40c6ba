lintel_add_test(lintel_simlab_tests
  SOURCES loop_score_test.cc
  DEPS lintel_simlab)
