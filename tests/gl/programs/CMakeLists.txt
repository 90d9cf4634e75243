# The GL test programs: C, compiled against Debian's headers and linked with Debian's Mesa
# (`cc prog.c -lOSMesa -lGLU -lm`), so that gl_programs_test.cpp can run each binary unchanged
# on Mesa and on Facet.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_MESA REQUIRED IMPORTED_TARGET osmesa glu)

facet_add_c_programs(facet_gl_programs
  PREFIX facet_gl_program_
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/tests/gl/programs
  LIBS PkgConfig::FACET_MESA m
  PROGRAMS
    accum
    alpha_test
    clip_stipple
    attrib_stack
    depth_cubes
    display_lists
    evaluators
    feedback
    fog
    framebuffer_objects
    glsl_fragment_depth_clip
    glsl_instancing
    glsl_lighting
    glsl_shaders
    glsl_textures
    lighting
    mipmaps
    nurbs
    occlusion_queries
    picking
    pixels
    point_parameters
    primitives
    sampler_objects
    quadrics
    shadow_map
    state_queries
    tessellation
    texture_units
    textures
    triangle_primitives
    two_sided
    vertex_arrays)

