facet_add_module(shading
  SOURCES
    light.cpp
    lighting.cpp
  DEPS facet::pipeline facet::geom)
