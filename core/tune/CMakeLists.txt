# tune: the parameter search (CMA-ES) over a labelled set, and its report.
lintel_add_library(lintel_tune
  SOURCES cmaes.cpp tune_report.cpp tuner.cpp
  PUBLIC_DEPS lintel_metrics lintel_params Eigen3::Eigen
  PRIVATE_DEPS opencv_imgproc)
