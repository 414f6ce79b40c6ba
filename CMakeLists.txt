# Lintel: doorway detection for a semi-autonomous wheelchair.
cmake_minimum_required(VERSION 3.25)
project(lintel VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(LINTEL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(LINTEL_BUILD_TESTS "Build the test suite" ON)
option(LINTEL_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
# OFF for the chair's laptop: core, calibration and every --no-gui command, without any Qt.
option(LINTEL_BUILD_GUI "Build the tuning bench (Qt 6 Widgets, Charts, SerialPort)" ON)

# Refuse dependency cycles between our own targets (as COLMAP does).
set_property(GLOBAL PROPERTY GLOBAL_DEPENDS_NO_CYCLES ON)

include(cmake/LintelOpenCV.cmake)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(cmake/LintelHelpers.cmake)

# LINTEL_FUZZ: only the Qt-free readers of outside bytes and their libFuzzer targets, built
# with clang, AddressSanitizer and UBSan (scripts/fuzz.sh).
option(LINTEL_FUZZ "Build only core and the libFuzzer targets (clang)" OFF)
if(LINTEL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(Ceres 2.1 REQUIRED)
if(LINTEL_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts SerialPort Test)
endif()

add_subdirectory(core)
add_subdirectory(calibration)
if(LINTEL_BUILD_GUI)
  add_subdirectory(resources)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(LINTEL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

include(cmake/LintelTargetGraph.cmake)
lintel_write_target_graph()
