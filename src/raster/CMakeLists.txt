facet_add_module(raster
  SOURCES
    arcs.cpp
    canvas.cpp
    line_pattern.cpp
    pixel_lists.cpp
    polygon_fill.cpp
  DEPS facet::core)
