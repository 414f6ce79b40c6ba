# tune: the parameter search (CMA-ES) over a labelled set, its report, and the training of the
# candidate scorer (boosted trees, OpenCV's ml module).
lintel_add_library(lintel_tune
  SOURCES cmaes.cpp door_model_train.cpp tune_report.cpp tuner.cpp
  PUBLIC_DEPS lintel_metrics lintel_params lintel_detect Eigen3::Eigen
  PRIVATE_DEPS opencv_imgproc opencv_ml)
