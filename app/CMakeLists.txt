# app: the `lintel` executable, the headless runner (--no-gui) and the GUI in one binary, and
# `lintel-sim-devices`, the simulated controller and glove on pseudo-terminals.
add_subdirectory(cli)
if(LINTEL_BUILD_GUI)
  add_subdirectory(devices)
  add_subdirectory(gui)
  set(lintel_front lintel_gui)
else()
  # Built for the chair without Qt: the bench is absent and says so.
  add_library(lintel_no_gui STATIC no_gui.cpp)
  target_link_libraries(lintel_no_gui PUBLIC lintel_cli)
  lintel_set_common(lintel_no_gui)
  set(lintel_front lintel_no_gui)
endif()

add_executable(lintel main.cpp)
target_link_libraries(lintel PRIVATE ${lintel_front} lintel_cli lintel_core)
target_compile_definitions(lintel PRIVATE LINTEL_VERSION="${PROJECT_VERSION}")
lintel_set_common(lintel)

add_executable(lintel-sim-devices sim_devices_main.cpp)
target_link_libraries(lintel-sim-devices PRIVATE lintel_sim)
lintel_set_common(lintel-sim-devices)

install(TARGETS lintel lintel-sim-devices RUNTIME)
