# camera: V4L2 capture through the kernel API (Qt-free).
lintel_add_library(lintel_camera
  SOURCES controls.cpp controls_json.cpp pixel_formats.cpp v4l2_camera.cpp
  PUBLIC_DEPS opencv_core
  PRIVATE_DEPS lintel_util nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
