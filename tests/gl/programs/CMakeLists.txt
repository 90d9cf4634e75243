# The GL test programs: C, compiled against Debian's headers and linked with Debian's Mesa
# (`cc prog.c -lOSMesa -lGLU -lm`), so that gl_programs_test.cpp can run each binary unchanged
# on Mesa and on Facet.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_MESA REQUIRED IMPORTED_TARGET osmesa glu)

set(programs
  accum
  alpha_test
  clip_stipple
  attrib_stack
  depth_cubes
  display_lists
  evaluators
  feedback
  fog
  lighting
  mipmaps
  nurbs
  occlusion_queries
  picking
  pixels
  point_parameters
  primitives
  quadrics
  shadow_map
  state_queries
  tessellation
  texture_units
  textures
  triangle_primitives
  two_sided
  vertex_arrays)

add_custom_target(facet_gl_programs)
foreach(program ${programs})
  add_executable(facet_gl_program_${program} ${program}.c)
  target_link_libraries(facet_gl_program_${program} PRIVATE PkgConfig::FACET_MESA m)
  set_target_properties(facet_gl_program_${program} PROPERTIES
    OUTPUT_NAME ${program}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/gl/programs
    UNITY_BUILD OFF)
  target_compile_options(facet_gl_program_${program} PRIVATE -Wall -Wextra)
  add_dependencies(facet_gl_programs facet_gl_program_${program})
endforeach()
