facet_add_module(raster
  SOURCES
    pixel_lists.cpp
  DEPS facet::core)
