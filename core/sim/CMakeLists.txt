# sim: the synthetic corridor world (scenes, renderer, ground truth, device link). Below
# the detector and the sources: it knows nothing of either. The device server is POSIX (pty, poll).
lintel_add_library(lintel_sim
  SOURCES
    builtin_scenes.cpp calibration_target.cpp camera.cpp controller_sim.cpp device_server.cpp link.cpp renderer.cpp
    scene_json.cpp sim_fault.cpp truth.cpp world.cpp
  PUBLIC_DEPS lintel_util lintel_protocol opencv_core nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
