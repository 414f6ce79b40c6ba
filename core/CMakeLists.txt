add_subdirectory(util)
add_subdirectory(protocol)
add_subdirectory(sim)
add_subdirectory(camera)

# core: the Qt-free detector, configuration, frame sources and evaluation.
lintel_add_library(lintel_core
  SOURCES
    atomic_file.cpp image_file.cpp label_edit.cpp leaf_match.cpp recording_source.cpp video_labels.cpp camera_frame.cpp candidate_score.cpp chain_segments.cpp collinear_merge.cpp config.cpp
    bookmarks.cpp coverage_match.cpp draw.cpp edges.cpp eval.cpp frame_cache.cpp frame_source.cpp
    param_table.cpp pipeline.cpp preprocess.cpp result_json.cpp sim_eval.cpp sim_source.cpp
    thesis_stages.cpp devices/controller.cpp devices/devices_config.cpp devices/glove.cpp
    devices/glove_patterns.cpp v4l2_source.cpp laser/align.cpp laser/laser_frame.cpp laser/laser_model.cpp laser/stripe.cpp
    laser/verify.cpp loop/doorway_loop.cpp loop/doorway_memory.cpp loop/frame_grabber.cpp
    loop/laser_account.cpp loop/loop_score.cpp loop/recording.cpp loop/tracker.cpp loop/pan_geometry.cpp loop/pair_measure.cpp loop/pair_taker.cpp loop/target_capture.cpp loop/recorded_pairs.cpp laser/target_row.cpp devices/serial_lookup.cpp
  PUBLIC_DEPS lintel_util lintel_sim lintel_protocol lintel_camera Eigen3::Eigen opencv_core opencv_imgproc nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_imgcodecs opencv_video opencv_videoio)

# tune: labelled sets held in memory, set-wide metrics and the parameter search (Qt-free).
lintel_add_library(lintel_tune
  SOURCES
    metrics/labelled_set.cpp metrics/set_metrics.cpp tune/cmaes.cpp tune/tuner.cpp
    tune/tune_report.cpp
  PUBLIC_DEPS lintel_core Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgcodecs opencv_imgproc)
