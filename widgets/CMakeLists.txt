# widgets: reusable Qt 6 widgets (image panes with shared zoom, the generated parameter panel).
lintel_add_library(lintel_widgets
  SOURCES glove_grid.cpp image_view.cpp param_panel.cpp qt_image.cpp range_plot.cpp sonar_ring.cpp
          view_sync.cpp
  PUBLIC_DEPS lintel_core Qt6::Widgets)
set_target_properties(lintel_widgets PROPERTIES AUTOMOC ON)
