# loop: the closed loop that runs on the chair (search, verify, notify, safe) as a state
# machine over frames, laser pairs and device replies given to it, the tracker, the laser's
# duty account and the host that drives the devices. Nothing here opens a frame source or
# knows the synthetic world (core/rig and core/simlab are above it).
lintel_add_library(lintel_loop
  SOURCES doorway_loop.cpp doorway_memory.cpp duty_window.cpp laser_account.cpp loop_events.cpp loop_host.cpp
          pair_measure.cpp pan_geometry.cpp retry_policy.cpp session_tally.cpp tracker.cpp
  PUBLIC_DEPS lintel_laser lintel_record lintel_detect lintel_devices lintel_speech lintel_params
              lintel_protocol nlohmann_json::nlohmann_json
  PRIVATE_DEPS lintel_util opencv_imgproc)
