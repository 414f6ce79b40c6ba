# speech: the phrase table, the queue's policy, espeak-ng's voice, the outputs (WAV, ALSA's
# null device), the channel in simulated time and on its own thread.
lintel_add_test(lintel_speech_tests
  SOURCES phrases_test.cc speech_queue_test.cc speaker_test.cc
  DEPS lintel_speech lintel_test_support)
