lintel_add_test(lintel_sim_tests
  SOURCES device_test.cc laser_safety_test.cc render_test.cc scene_test.cc
  DEPS lintel_core lintel_sim opencv_imgproc)
