find_package(benchmark REQUIRED)
add_executable(lintel_bench pipeline_bench.cc)
target_link_libraries(lintel_bench PRIVATE lintel_core opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(lintel_bench PRIVATE
  LINTEL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
lintel_set_common(lintel_bench)

add_executable(lintel_sim_bench sim_bench.cc)
target_link_libraries(lintel_sim_bench PRIVATE lintel_core benchmark::benchmark benchmark::benchmark_main)
lintel_set_common(lintel_sim_bench)

if(LINTEL_BUILD_GUI)
  add_executable(lintel_gui_bench gui_latency_bench.cc)
  target_link_libraries(lintel_gui_bench PRIVATE lintel_gui benchmark::benchmark)
  target_compile_definitions(lintel_gui_bench PRIVATE LINTEL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  lintel_set_common(lintel_gui_bench)
endif()

add_executable(lintel_metrics_bench metrics_bench.cc)
target_link_libraries(lintel_metrics_bench PRIVATE lintel_tune benchmark::benchmark)
target_compile_definitions(lintel_metrics_bench PRIVATE
  LINTEL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
lintel_set_common(lintel_metrics_bench)

# A measurement, not a benchmark: where each building's doors are lost, stage by stage.
add_executable(lintel_bench_candidate_recall candidate_recall.cc)
target_link_libraries(lintel_bench_candidate_recall PRIVATE lintel_core)
lintel_set_common(lintel_bench_candidate_recall)

# Speech: the loop's decision to the first sample handed to the sound output.
add_executable(lintel_speech_bench speech_bench.cc)
target_link_libraries(lintel_speech_bench PRIVATE lintel_speech lintel_rig lintel_test_simtime benchmark::benchmark)
lintel_set_common(lintel_speech_bench)
