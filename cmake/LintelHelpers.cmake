# Small helpers so that every library and test is declared the same way.

set(LINTEL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

function(lintel_set_common target)
  target_compile_options(${target} PRIVATE ${LINTEL_WARNINGS})
  if(LINTEL_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# lintel_add_library(NAME SOURCES ... DEPS ...)
function(lintel_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  lintel_set_common(${name})
endfunction()

# lintel_add_test(NAME SOURCES ... DEPS ...): one gtest executable per area, run by CTest.
function(lintel_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LINTEL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    LINTEL_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures"
    LINTEL_BINARY_PATH="$<TARGET_FILE:lintel>")
  lintel_set_common(${name})
  include(GoogleTest)
  # SERIAL: tests that run in real time against a clock (the closed loop) run alone, so the
  # rest of the suite does not take their CPU.
  if(ARG_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()
