# GLUT test programs besides the texts' (examples/glut/): C, compiled against Debian's headers and
# linked with Debian's freeglut (`cc prog.c -lglut -lGLU -lGL`), run by glut_programs_test.cpp on
# freeglut and on Facet.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_FREEGLUT REQUIRED IMPORTED_TARGET glut gl glu)

facet_add_c_programs(facet_glut_programs
  PREFIX facet_glut_program_
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/tests/glut/programs
  LIBS PkgConfig::FACET_FREEGLUT m
  PROGRAMS
    accum_antialias
    alpha_blend
    bezier_curve
    checker
    clip_planes
    color_material
    core_profile
    cube_map
    depth_of_field
    display_list_torus
    feedback_points
    fog_teapots
    font_metrics
    front_buffer
    glut_api
    input_echo
    lit_scene
    logic_op
    material_grid
    mipmap_levels
    motion_blur
    moving_light
    multisample
    multitexture
    no_init
    no_window
    nurbs
    pick_squares
    pixel_rectangles
    planar_shadow
    planet
    polygon_offset
    quadric_objects
    robot_arm
    shapes
    spot_light
    stencil_decal
    stipple
    subwindows
    teapots
    tess_star
    texgen_teapot
    texture_3d
    texture_subimage
    two_sided
    unproject
    vertex_arrays
    viewports)

# The reference runs' frame capture and input, preloaded into a program on freeglut under Xvfb;
# it reads the input script with Facet's own parser (compiled in: the rest of facet::glut would
# put GLUT's names in the library, in front of freeglut's).
add_library(facet_freeglut_capture SHARED ../capture/freeglut_capture.cpp
                                          ${PROJECT_SOURCE_DIR}/src/glut/event_script.cpp)
target_include_directories(facet_freeglut_capture PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(facet_freeglut_capture PRIVATE PkgConfig::FACET_FREEGLUT ${CMAKE_DL_LIBS})
# (Not instrumented under the sanitizers: it is the oracle's, not under test.)
target_compile_options(facet_freeglut_capture PRIVATE -fno-sanitize=all)
target_link_options(facet_freeglut_capture PRIVATE -fno-sanitize=all)
set_target_properties(facet_freeglut_capture PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/glut
  UNITY_BUILD OFF)
add_dependencies(facet_glut_programs facet_freeglut_capture)

# Those that load GL's entry points with GLEW, as the texts' shader programs do: GLUT's shapes
# through a program's attributes, and GLSL programs of the kind GLSL courses teach, with the
# texts' InitShader and matrices (examples/glsl/).
pkg_check_modules(FACET_GLEW REQUIRED IMPORTED_TARGET glew glut gl glu)
set(FACET_GLSL_COURSE_PROGRAMS
  blur
  brick
  deferred
  environment_map
  fog
  gooch
  hemisphere
  instancing
  lattice
  light_map
  mandelbrot
  normal_map
  post_processing
  refraction
  shadow_map
  spotlight
  sprites
  stripes
  toon
  twist)
facet_add_c_programs(facet_glut_shader_programs
  PREFIX facet_glut_program_
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/tests/glut/programs
  LIBS PkgConfig::FACET_GLEW m
  PROGRAMS
    shader_shapes
    ${FACET_GLSL_COURSE_PROGRAMS})
foreach(program IN LISTS FACET_GLSL_COURSE_PROGRAMS)
  target_include_directories(facet_glut_program_${program} PRIVATE
                             ${PROJECT_SOURCE_DIR}/examples/glsl)
endforeach()
