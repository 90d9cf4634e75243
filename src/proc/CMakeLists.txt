facet_add_module(proc
  SOURCES
    sierpinski_gasket.cpp
  DEPS facet::geom)
