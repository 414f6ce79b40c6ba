lintel_add_test(lintel_rig_tests
  SOURCES pair_taker_test.cc
  DEPS lintel_rig)
