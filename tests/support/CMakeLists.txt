# support: what many tests share: drawn door scenes, a folder per test, running the real binary.
add_library(lintel_test_support STATIC run_binary.cc temp_dir.cc test_scenes.cc)
target_include_directories(lintel_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lintel_test_support PUBLIC opencv_core nlohmann_json::nlohmann_json GTest::gtest
                      PRIVATE opencv_imgproc)
target_compile_definitions(lintel_test_support PRIVATE LINTEL_BINARY_PATH="$<TARGET_FILE:lintel>")
lintel_set_common(lintel_test_support)
if(LINTEL_BUILD_GUI)
  add_subdirectory(qt)
endif()

# The chair in simulated time (sim_time_rig.h): the runner's LoopHost with the simulated
# controller and glove on lines in memory.
add_library(lintel_test_simtime STATIC sim_time_rig.cc)
target_include_directories(lintel_test_simtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lintel_test_simtime PUBLIC lintel_loop lintel_rig lintel_simlab lintel_sources lintel_sim GTest::gtest)
lintel_set_common(lintel_test_simtime)
