# metrics: labelled sets held in memory and set-wide metrics (one tally for eval and the panel).
lintel_add_library(lintel_metrics
  SOURCES labelled_set.cpp set_metrics.cpp suite.cpp
  PUBLIC_DEPS lintel_eval lintel_sources lintel_detect
  PRIVATE_DEPS opencv_imgcodecs opencv_imgproc)
