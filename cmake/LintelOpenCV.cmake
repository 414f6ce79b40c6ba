# OpenCV, the modules Lintel uses. Debian's OpenCVConfig.cmake comes only with libopencv-dev,
# which depends on every module, highgui among them and with it Qt 5 Widgets. The chair's
# headless build (scripts/install-deps.sh --headless) installs only the modules' own -dev
# packages; there the imported targets are made here from their headers and libraries.
set(LINTEL_OPENCV_MODULES core imgproc imgcodecs videoio video ml)
find_package(OpenCV 4.6 QUIET COMPONENTS ${LINTEL_OPENCV_MODULES})
if(NOT OpenCV_FOUND)
  find_path(LINTEL_OPENCV_INCLUDE_DIR opencv2/core/version.hpp PATH_SUFFIXES opencv4)
  if(NOT LINTEL_OPENCV_INCLUDE_DIR)
    message(FATAL_ERROR "OpenCV 4.6 not found: run scripts/install-deps.sh (or --headless)")
  endif()
  file(STRINGS "${LINTEL_OPENCV_INCLUDE_DIR}/opencv2/core/version.hpp" version_lines
       REGEX "#define CV_VERSION_(MAJOR|MINOR) ")
  string(REGEX REPLACE ".*MAJOR +([0-9]+).*" "\\1" major "${version_lines}")
  string(REGEX REPLACE ".*MINOR +([0-9]+).*" "\\1" minor "${version_lines}")
  if(major LESS 4 OR (major EQUAL 4 AND minor LESS 6))
    message(FATAL_ERROR "OpenCV ${major}.${minor} found; Lintel needs 4.6 or later")
  endif()
  foreach(module ${LINTEL_OPENCV_MODULES})
    find_library(LINTEL_OPENCV_${module}_LIBRARY opencv_${module})
    if(NOT LINTEL_OPENCV_${module}_LIBRARY)
      message(FATAL_ERROR "OpenCV module ${module} not found: install libopencv-${module}-dev")
    endif()
    add_library(opencv_${module} SHARED IMPORTED)
    set_target_properties(opencv_${module} PROPERTIES
      IMPORTED_LOCATION "${LINTEL_OPENCV_${module}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${LINTEL_OPENCV_INCLUDE_DIR}")
  endforeach()
  message(STATUS "OpenCV ${major}.${minor} from its module packages (no OpenCVConfig.cmake)")
endif()
