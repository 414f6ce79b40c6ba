# detect: the doorway candidate search, pure stage functions over cv::Mat (thesis and default).
lintel_add_library(lintel_detect
  SOURCES candidate_score.cpp door_features.cpp door_model.cpp chain_segments.cpp collinear_merge.cpp coverage_match.cpp draw.cpp
          vanishing_point.cpp
          edges.cpp leaf_match.cpp pipeline.cpp preprocess.cpp result_json.cpp thesis_stages.cpp
  PUBLIC_DEPS lintel_params opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS lintel_util opencv_imgproc)
