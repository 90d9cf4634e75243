# The OpenGL API on Facet's pipeline (1.5's fixed function, and GLSL programs through facet::glsl): the context and its state, one file per state group,
# and the OSMesa context API (docs/gl.md). The drop-in libraries (src/dropin/) export it.
facet_add_module(gl
  SOURCES
    accum.cpp
    aliases.cpp
    attrib_stack.cpp
    begin_end.cpp
    blend.cpp
    buffer_objects.cpp
    buffers.cpp
    clip_planes.cpp
    color_index.cpp
    color_tables.cpp
    context.cpp
    convolution.cpp
    current.cpp
    depth.cpp
    display_list.cpp
    draw_pixels.cpp
    enable.cpp
    error_flag.cpp
    evaluators.cpp
    feedback.cpp
    fixed_function.cpp
    fog.cpp
    framebuffer_objects.cpp
    framebuffers.cpp
    get.cpp
    get_string.cpp
    glx.cpp
    hint.cpp
    histogram.cpp
    imaging.cpp
    immediate_vertices.cpp
    lighting.cpp
    matrix.cpp
    multisample.cpp
    occlusion_queries.cpp
    osmesa.cpp
    pixel_formats.cpp
    pixel_transfer.cpp
    point_line.cpp
    program_draw.cpp
    polygon.cpp
    raster_pos.cpp
    read_pixels.cpp
    sampler_objects.cpp
    selection.cpp
    shader_objects.cpp
    stencil.cpp
    texture_environment.cpp
    texture_generation.cpp
    texture_image.cpp
    texture_objects.cpp
    texture_parameters.cpp
    uniforms.cpp
    vertex_arrays.cpp
    vertex_attribs.cpp
    vertex_source.cpp
    viewport.cpp
    window_system.cpp
  DEPS facet::pipeline facet::shading facet::geom facet::glsl
  PRIVATE_LIBS ${CMAKE_DL_LIBS})
set_source_files_properties(get_string.cpp PROPERTIES COMPILE_DEFINITIONS
                            "FACET_VERSION=\"${PROJECT_VERSION}\"")
# Every entry point is defined against the prototype Debian's headers declare for it (glext.h
# declares those of GL 1.2 on only with this), so a signature that differs from the ABI fails
# to compile.
target_compile_definitions(facet_gl PRIVATE GL_GLEXT_PROTOTYPES)
# Every GL call first reads the thread's current context, a thread_local. In a shared library
# the default TLS model calls __tls_get_addr for each read (10-pixel triangles in immediate mode
# make 600,000 calls a frame); TLS descriptors resolve it to an offset from the thread pointer
# once the library is loaded, and, unlike the initial-exec model, still let a process dlopen the
# library late.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(facet_gl PRIVATE -mtls-dialect=gnu2)
endif()
