# rig: the loop's camera on its own thread (any frame source, a sim: one paced in real time),
# laser on/off pairs taken through the controller, the calibration target's capture and
# recorded pairs read back.
lintel_add_library(lintel_rig
  SOURCES frame_grabber.cpp pair_taker.cpp recorded_pairs.cpp target_capture.cpp
  PUBLIC_DEPS lintel_loop lintel_sources lintel_sim lintel_laser lintel_devices
  PRIVATE_DEPS lintel_util lintel_protocol)
