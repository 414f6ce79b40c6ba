# The candidate score, set-wide metrics with the precision-recall curve, CMA-ES and the
# cross-validated tuner; the `tune` command end to end.
lintel_add_test(lintel_tune_tests
  SOURCES score_test.cc metrics_test.cc cmaes_test.cc tuner_test.cc tune_command_test.cc
          door_model_test.cc
  DEPS lintel_tune lintel_config lintel_test_support opencv_imgcodecs opencv_videoio opencv_ml)
