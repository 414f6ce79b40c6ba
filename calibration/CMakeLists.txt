# calibration: fitting the laser range finder's model with Ceres (Qt-free).
lintel_add_library(lintel_calibration
  SOURCES laser_calibration.cpp
  PUBLIC_DEPS lintel_core
  PRIVATE_DEPS Ceres::ceres)
