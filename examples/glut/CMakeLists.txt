# The texts' GLUT programs (SPEC.md §16a), C as printed with the texts' mistakes corrected,
# compiled against Debian's headers and linked with Debian's freeglut and GL (`cc prog.c -lglut
# -lGLU -lGL`), so that they run unchanged on freeglut and, with LD_LIBRARY_PATH at
# build/<preset>/dropin, on Facet (docs/glut.md; tests/glut/glut_programs_test.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_FREEGLUT REQUIRED IMPORTED_TARGET glut glu gl)

facet_add_c_programs(facet_glut_examples
  PREFIX facet_glut_example_
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/examples/glut
  LIBS PkgConfig::FACET_FREEGLUT m
  PROGRAMS
    gasket_3d
    gasket_points
    gasket_triangles
    line_segment
    menu_squares
    menu_triangle
    reshape
    rotating_square
    simple
    squares)
