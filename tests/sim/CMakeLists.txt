# The synthetic world: scenes, rendering, the simulated devices over ptys, and their laser
# safety driven by the chair's own clients (core/devices) and loop.
lintel_add_test(lintel_sim_tests
  SOURCES device_test.cc laser_safety_test.cc render_test.cc scene_test.cc
  DEPS lintel_sim lintel_sources lintel_devices lintel_loop lintel_test_support opencv_imgproc)
