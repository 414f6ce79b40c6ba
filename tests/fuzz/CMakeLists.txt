# libFuzzer targets (LINTEL_FUZZ=ON with clang): one per reader of outside bytes.
foreach(target controller_parser glove_decoder config scene recording yolo_labels bookmarks video_labels)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_link_libraries(${target}_fuzz PRIVATE lintel_core)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
