# GLUT on Facet (docs/glut.md): freeglut's API over the window-system binding of the gl module
# (include/facet/gl/window_system.hpp), with a headless back end. Like GLU it calls GL through
# its C entry points and is not linked to facet::gl: the drop-in libglut.so.3 must reach the GL
# of libOSMesa.so.8, not a copy of its own; a program or test links both.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_SDL2 REQUIRED IMPORTED_TARGET sdl2 x11)
facet_add_module(glut
  SOURCES
    bitmap_fonts.cpp
    callbacks.cpp
    display_mode.cpp
    event_script.cpp
    game_mode.cpp
    geometry.cpp
    gl_access.cpp
    headless_backend.cpp
    init.cpp
    main_loop.cpp
    menus.cpp
    overlays.cpp
    polyhedra.cpp
    popup_menus.cpp
    round_shapes.cpp
    run_options.cpp
    runtime.cpp
    script_player.cpp
    sdl_backend.cpp
    state.cpp
    stroke_fonts.cpp
    teapot.cpp
    windows.cpp
  DEPS facet::geom
  PRIVATE_LIBS PkgConfig::FACET_SDL2)
# (GL 2.0's buffer objects and generic attributes, which the shapes feed: geometry.cpp.)
target_compile_definitions(facet_glut PRIVATE GL_GLEXT_PROTOTYPES)

# The bitmap fonts' glyphs, drawn from the DejaVu outline fonts at build time
# (bitmap_font_generator.cpp).
set(FACET_DEJAVU_DIR /usr/share/fonts/truetype/dejavu CACHE PATH
    "Where the DejaVu fonts are (Debian's fonts-dejavu-core)")
add_executable(facet_glut_bitmap_font_generator bitmap_font_generator.cpp)
facet_set_warnings(facet_glut_bitmap_font_generator)
target_link_libraries(facet_glut_bitmap_font_generator PRIVATE facet::raster)
set(FACET_BITMAP_GLYPHS ${CMAKE_CURRENT_BINARY_DIR}/bitmap_glyphs.cpp)
add_custom_command(
  OUTPUT ${FACET_BITMAP_GLYPHS}
  COMMAND facet_glut_bitmap_font_generator ${FACET_DEJAVU_DIR} ${FACET_BITMAP_GLYPHS}
  DEPENDS facet_glut_bitmap_font_generator
  COMMENT "Drawing GLUT's bitmap fonts from DejaVu")
target_sources(facet_glut PRIVATE ${FACET_BITMAP_GLYPHS})
set_source_files_properties(${FACET_BITMAP_GLYPHS} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
