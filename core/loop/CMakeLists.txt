# loop: the closed loop that runs on the chair (search, verify, notify, safe), the tracker, the
# laser's duty account, laser pairs from the rig, and captures for calibration.
lintel_add_library(lintel_loop
  SOURCES doorway_loop.cpp doorway_memory.cpp frame_grabber.cpp laser_account.cpp loop_events.cpp
          loop_host.cpp loop_score.cpp session_tally.cpp
          pair_measure.cpp pair_taker.cpp pan_geometry.cpp recorded_pairs.cpp sim_capture.cpp
          retry_policy.cpp target_capture.cpp tracker.cpp
  PUBLIC_DEPS lintel_laser lintel_record lintel_sources lintel_detect lintel_devices lintel_sim
              lintel_speech nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_imgproc)
