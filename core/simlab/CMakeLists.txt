# simlab: the synthetic world as a judge, above the loop: a closed-loop run scored against the
# world's truth, and calibration samples captured from the synthetic target.
lintel_add_library(lintel_simlab
  SOURCES loop_score.cpp sim_capture.cpp
  PUBLIC_DEPS lintel_loop lintel_sim lintel_laser
  PRIVATE_DEPS lintel_sources lintel_util)
