# speech: spoken announcements beside the glove. The phrase table, the queue's policy (pure),
# espeak-ng's voice into memory, and the outputs (ALSA, WAV files, memory).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)
lintel_add_library(lintel_speech
  SOURCES audio_out.cpp phrases.cpp speaker.cpp speech_queue.cpp utterance.cpp voice.cpp
  PUBLIC_DEPS lintel_params lintel_util
  PRIVATE_DEPS PkgConfig::ESPEAK_NG PkgConfig::ALSA)
