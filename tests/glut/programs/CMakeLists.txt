# GLUT test programs besides the texts' (examples/glut/): C, compiled against Debian's headers and
# linked with Debian's freeglut (`cc prog.c -lglut -lGL`), run by glut_programs_test.cpp on
# freeglut and on Facet.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_FREEGLUT REQUIRED IMPORTED_TARGET glut gl)

set(programs
  input_echo
  no_init
  no_window)

add_custom_target(facet_glut_programs)
foreach(program IN LISTS programs)
  set(target facet_glut_program_${program})
  add_executable(${target} ${program}.c)
  target_link_libraries(${target} PRIVATE PkgConfig::FACET_FREEGLUT)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${program}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/glut/programs
    UNITY_BUILD OFF)
  add_dependencies(facet_glut_programs ${target})
endforeach()
