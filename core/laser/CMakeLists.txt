# laser: the stripe in a laser-on/off pair, rows to range, wall segments, doorway verification.
lintel_add_library(lintel_laser
  SOURCES align.cpp laser_frame.cpp laser_model.cpp stripe.cpp target_row.cpp verify.cpp
  PUBLIC_DEPS lintel_params opencv_core
  PRIVATE_DEPS Eigen3::Eigen opencv_imgproc opencv_video)
