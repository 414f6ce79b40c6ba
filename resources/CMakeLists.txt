# resources: the bench's icons compiled in (lintel.qrc), and the desktop entry and icon that
# `cmake --install` puts where a desktop finds them.
lintel_add_library(lintel_resources
  SOURCES resources.cpp lintel.qrc
  PUBLIC_DEPS Qt6::Core)
set_target_properties(lintel_resources PROPERTIES AUTORCC ON)

include(GNUInstallDirs)
install(FILES lintel.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/lintel.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
