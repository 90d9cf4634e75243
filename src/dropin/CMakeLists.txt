# The drop-in libraries: Facet's GL under the names and sonames of the system's, in
# ${CMAKE_BINARY_DIR}/dropin/, so that a program built against Debian's Mesa runs on Facet with
# LD_LIBRARY_PATH pointing there (DESIGN.md "The GL libraries", docs/gl.md).
#
#   libOSMesa.so.8  the implementation: every GL entry point and the OSMesa API, as Mesa's
#                   libOSMesa exports them
#   libGL.so.1      for programs linked with -lGL: its dependency on libOSMesa.so.8 puts the
#                   same entry points (and the same contexts) in the program's symbol scope
#   libGLU.so.1     GLU, calling GL through those entry points
#   libglut.so.3.12 GLUT (freeglut 3.4's soname, which programs linked with Debian's -lglut
#                   ask for; libglut.so.3 beside it for the name freeglut 3 has elsewhere),
#                   calling GL and the window-system binding of libOSMesa.so.8
#
# One library holds the state: two copies of the implementation in one process would each
# have their own current context.
set(FACET_DROPIN_DIR ${CMAKE_BINARY_DIR}/dropin CACHE INTERNAL "")

function(facet_dropin_library target name soversion version_script)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${name}
    SOVERSION ${soversion}
    VERSION ${soversion}.0.0
    LIBRARY_OUTPUT_DIRECTORY ${FACET_DROPIN_DIR})
  target_link_options(${target} PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/${version_script}
    -Wl,--no-undefined)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/${version_script})
endfunction()

add_library(facet_dropin_osmesa SHARED dropin.c)
target_link_libraries(facet_dropin_osmesa PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,facet::gl>")
facet_dropin_library(facet_dropin_osmesa OSMesa 8 osmesa.map)

add_library(facet_dropin_gl SHARED dropin.c)
target_link_libraries(facet_dropin_gl PRIVATE facet_dropin_osmesa)
target_link_options(facet_dropin_gl PRIVATE -Wl,--no-as-needed)
facet_dropin_library(facet_dropin_gl GL 1 gl.map)

add_library(facet_dropin_glu SHARED dropin.c)
target_link_libraries(facet_dropin_glu PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,facet::glu>"
                                               facet_dropin_osmesa)
facet_dropin_library(facet_dropin_glu GLU 1 glu.map)

add_library(facet_dropin_glut SHARED dropin.c)
target_link_libraries(facet_dropin_glut PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,facet::glut>"
                                                facet_dropin_osmesa)
facet_dropin_library(facet_dropin_glut glut 3.12 glut.map)
add_custom_command(TARGET facet_dropin_glut POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E create_symlink libglut.so.3.12
                           ${FACET_DROPIN_DIR}/libglut.so.3)

add_custom_target(facet_dropin DEPENDS facet_dropin_osmesa facet_dropin_gl facet_dropin_glu
                                       facet_dropin_glut)
