# calibration: fitting the laser range finder's model with Ceres, and the samples file that
# captures write and fits read (Qt-free).
lintel_add_library(lintel_calibration
  SOURCES laser_calibration.cpp samples_file.cpp
  PUBLIC_DEPS lintel_laser lintel_util opencv_core
  PRIVATE_DEPS Ceres::ceres opencv_imgcodecs nlohmann_json::nlohmann_json)
