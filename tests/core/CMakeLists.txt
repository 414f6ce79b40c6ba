lintel_add_test(lintel_core_tests
  SOURCES
    config_test.cc devices_config_test.cc guarded_test.cc doors_dataset_test.cc eval_test.cc frame_cache_test.cc frame_source_test.cc
    merge_test.cc output_safety_test.cc suite_test.cc vanishing_point_test.cc video_labels_test.cc
    param_table_test.cc
    stages_test.cc
  DEPS lintel_core lintel_test_support opencv_imgcodecs opencv_videoio)
