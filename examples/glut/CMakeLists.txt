# The texts' GLUT programs (SPEC.md §16a), C as printed with the texts' mistakes corrected,
# compiled against Debian's headers and linked with Debian's freeglut and GL
# (`cc prog.c -lglut -lGLU -lGL`), so that they run unchanged on freeglut and, with LD_LIBRARY_PATH at
# build/<preset>/dropin, on Facet (docs/glut.md; tests/glut/glut_programs_test.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_FREEGLUT REQUIRED IMPORTED_TARGET glut glu gl)

set(programs
  gasket_3d
  gasket_points
  gasket_triangles
  line_segment
  menu_triangle
  reshape
  simple
  squares)

add_custom_target(facet_glut_examples)
foreach(program IN LISTS programs)
  set(target facet_glut_example_${program})
  add_executable(${target} ${program}.c)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${program}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples/glut
    C_STANDARD 99
    UNITY_BUILD OFF)
  target_link_libraries(${target} PRIVATE PkgConfig::FACET_FREEGLUT m)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  add_dependencies(facet_glut_examples ${target})
endforeach()
