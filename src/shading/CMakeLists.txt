facet_add_module(shading
  SOURCES
    bump_mapping.cpp
    environment_mapping.cpp
    fog.cpp
    light.cpp
    lighting.cpp
    lit_shaders.cpp
    procedural_textures.cpp
    projector.cpp
    shadow_map.cpp
    texture_mapping.cpp
    textured_shaders.cpp
  DEPS facet::pipeline facet::geom)
