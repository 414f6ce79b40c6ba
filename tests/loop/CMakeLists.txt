# The loop's state machine in simulated time over the synthetic world (tests/support's rig
# brings the world, the simulated controller and the scorer).
lintel_add_test(lintel_loop_tests
  SOURCES duty_window_test.cc loop_test.cc retry_policy_test.cc session_tally_test.cc
  DEPS lintel_loop lintel_test_simtime)

# Real time over ptys: each run lasts as long as the scene's path (15-30 s).
lintel_add_test(lintel_loop_e2e_tests SERIAL
  SOURCES loop_e2e_test.cc
  DEPS lintel_test_support)
add_dependencies(lintel_loop_e2e_tests lintel)

# Faults in simulated time against the simulated controller (tests/support/sim_time_rig.h).
lintel_add_test(lintel_loop_fault_tests
  SOURCES loop_faults_test.cc
  DEPS lintel_loop lintel_test_simtime)

# Speech beside the glove in simulated time (espeak-ng into memory).
lintel_add_test(lintel_speech_loop_tests
  SOURCES speech_loop_test.cc
  DEPS lintel_loop lintel_speech lintel_test_simtime)
