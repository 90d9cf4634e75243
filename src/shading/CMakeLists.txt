facet_add_module(shading
  SOURCES
    bump_mapping.cpp
    environment_mapping.cpp
    fog.cpp
    fragment_stages.cpp
    fragment_stages_avx2.cpp
    fragment_stages_avx512.cpp
    fragment_stages_sse.cpp
    light.cpp
    lighting.cpp
    lit_shaders.cpp
    procedural_textures.cpp
    projector.cpp
    shadow_map.cpp
    texture_mapping.cpp
    textured_shaders.cpp
  DEPS facet::pipeline facet::geom)
# Each compiles the SIMD lanes of many shaders: kept out of the unity batches, to compile in
# parallel.
set_source_files_properties(fragment_stages.cpp fragment_stages_avx2.cpp fragment_stages_avx512.cpp
                            fragment_stages_sse.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
