facet_add_module(pipeline
  SOURCES
    accumulation_buffer.cpp
    convolution.cpp
    cube_map.cpp
    fragment_stages.cpp
    fragment_stages_avx2.cpp
    fragment_stages_avx512.cpp
    fragment_stages_sse.cpp
    framebuffer.cpp
    primitive_assembly.cpp
    renderer.cpp
    sampler.cpp
    texture.cpp
    texture_environment.cpp
    tile_bins.cpp
    vertex_input.cpp
  DEPS facet::core facet::clip facet::xform)
# Each compiles the SIMD lanes of many shaders: kept out of the unity batches, to compile in
# parallel.
set_source_files_properties(fragment_stages.cpp fragment_stages_avx2.cpp fragment_stages_avx512.cpp
                            fragment_stages_sse.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
