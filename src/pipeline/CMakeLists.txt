facet_add_module(pipeline
  SOURCES
    framebuffer.cpp
    primitive_assembly.cpp
    renderer.cpp
    tile_bins.cpp
    vertex_input.cpp
  DEPS facet::core facet::clip facet::xform)
