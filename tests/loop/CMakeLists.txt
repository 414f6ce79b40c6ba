lintel_add_test(lintel_loop_tests
  SOURCES loop_test.cc loop_score_test.cc recording_test.cc pair_taker_test.cc retry_policy_test.cc
          session_tally_test.cc
  DEPS lintel_core)

# Real time over ptys: each run lasts as long as the scene's path (15-30 s).
lintel_add_test(lintel_loop_e2e_tests SERIAL
  SOURCES loop_e2e_test.cc
  DEPS lintel_test_support)
add_dependencies(lintel_loop_e2e_tests lintel)

# Faults in simulated time against the simulated controller (tests/support/sim_time_rig.h).
lintel_add_test(lintel_loop_fault_tests
  SOURCES loop_faults_test.cc
  DEPS lintel_core lintel_test_simtime)

# Speech beside the glove in simulated time (espeak-ng into memory).
lintel_add_test(lintel_speech_loop_tests
  SOURCES speech_loop_test.cc
  DEPS lintel_core lintel_test_simtime)
