# eval: labels (YOLO, video labels, sim truth), matching candidates to them, and bookmarks.
lintel_add_library(lintel_eval
  SOURCES bookmarks.cpp eval.cpp label_edit.cpp sim_eval.cpp stills_labels.cpp video_labels.cpp
  PUBLIC_DEPS lintel_detect lintel_sources lintel_sim
  PRIVATE_DEPS lintel_util nlohmann_json::nlohmann_json opencv_imgproc)
