# widgets: reusable Qt 6 widgets (image panes with shared zoom, the generated parameter panel).
lintel_add_library(lintel_widgets
  SOURCES colours.cpp glove_grid.cpp icons.cpp image_view.cpp param_panel.cpp qt_image.cpp range_plot.cpp sonar_ring.cpp
          view_sync.cpp
  PUBLIC_DEPS lintel_laser lintel_params lintel_protocol Qt6::Widgets)
set_target_properties(lintel_widgets PROPERTIES AUTOMOC ON)
