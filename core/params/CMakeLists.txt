# params: the detector's parameters and the one table (name, range, unit, help) that drives
# the sliders, the config file and the command-line overrides.
lintel_add_library(lintel_params
  SOURCES param_table.cpp
  PUBLIC_DEPS lintel_util)
