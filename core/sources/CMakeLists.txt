# sources: where frames come from (image, folder, video, V4L2 camera, the synthetic world,
# recordings), frames fitted to 640x480, and the frame cache for stepping.
lintel_add_library(lintel_sources
  SOURCES camera_frame.cpp frame_cache.cpp frame_source.cpp image_file.cpp recording_source.cpp
          sim_source.cpp v4l2_source.cpp
  PUBLIC_DEPS lintel_camera lintel_record lintel_sim opencv_core
  PRIVATE_DEPS opencv_imgcodecs opencv_imgproc opencv_videoio)
