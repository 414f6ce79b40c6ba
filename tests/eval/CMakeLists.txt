# Labels and scoring one image or frame (the set-wide tally, core/metrics, sums the image
# tests' results once).
lintel_add_test(lintel_eval_tests
  SOURCES eval_test.cc video_labels_test.cc
  DEPS lintel_eval lintel_metrics lintel_test_support opencv_imgcodecs opencv_imgproc)
