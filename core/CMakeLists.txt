# core: the Qt-free part of Lintel, one library per folder, lowest layer first. A folder may
# use only the folders above it in this list (CMake refuses a cycle: GLOBAL_DEPENDS_NO_CYCLES).
add_subdirectory(util)      # JSON reading, atomic files, errors
add_subdirectory(protocol)  # controller and glove bytes
add_subdirectory(camera)    # V4L2 capture
add_subdirectory(sim)       # the synthetic world and its simulated devices
add_subdirectory(params)    # the one parameter table
add_subdirectory(detect)    # the candidate search stages
add_subdirectory(devices)   # controller and glove clients
add_subdirectory(laser)     # stripe, range, walls, verification
add_subdirectory(record)    # the recording file format
add_subdirectory(sources)   # frame sources: images, video, camera, sim, recordings
add_subdirectory(config)    # the config file
add_subdirectory(eval)      # labels and scoring
add_subdirectory(speech)    # spoken announcements (espeak-ng)
add_subdirectory(loop)      # the closed loop that runs on the chair
add_subdirectory(rig)       # the loop's camera thread, laser pairs and target captures
add_subdirectory(simlab)    # the synthetic world as a judge of the loop and of calibration
add_subdirectory(metrics)   # set-wide metrics
add_subdirectory(tune)      # the parameter search

# Everything in core, for the application and the tests that use most of it.
add_library(lintel_core INTERFACE)
target_link_libraries(lintel_core INTERFACE
  lintel_util lintel_protocol lintel_camera lintel_sim lintel_params lintel_detect
  lintel_devices lintel_laser lintel_record lintel_sources lintel_config lintel_eval
  lintel_speech lintel_loop lintel_rig lintel_simlab lintel_metrics lintel_tune)
