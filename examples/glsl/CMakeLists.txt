# The texts' shader programs (SPEC.md §16a, 000's GLSL chapter), C compiled against Debian's
# headers and linked with Debian's GLEW, freeglut and GL (`cc prog.c -lGLEW -lglut -lGL`), so
# that they run unchanged on Mesa and freeglut and, with LD_LIBRARY_PATH at
# build/<preset>/dropin, on Facet (docs/glsl.md; tests/glut/glut_programs_test.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_GLEW REQUIRED IMPORTED_TARGET glew glut gl)

facet_add_c_programs(facet_glsl_examples
  PREFIX facet_glsl_example_
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/examples/glsl
  LIBS PkgConfig::FACET_GLEW m
  PROGRAMS
    color_cube
    gasket_3d
    gasket_points
    gasket_triangles
    particles
    rotating_square
    shaded_sphere
    textured_cube
    triangle
    wave)
