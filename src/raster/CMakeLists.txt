facet_add_module(raster
  SOURCES
    pixel_lists.cpp
    polygon_fill.cpp
  DEPS facet::core)
