lintel_add_test(lintel_camera_tests
  SOURCES camera_test.cc
  DEPS lintel_camera opencv_imgcodecs opencv_imgproc)

# Runs only inside the vivid VM (scripts/vivid-vm.sh), so it is built but not given to ctest.
add_executable(lintel_vivid_vm_test vivid_vm_test.cc)
target_link_libraries(lintel_vivid_vm_test PRIVATE lintel_core lintel_camera GTest::gtest GTest::gtest_main)
lintel_set_common(lintel_vivid_vm_test)
