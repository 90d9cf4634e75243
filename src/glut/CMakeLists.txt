# GLUT on Facet (docs/glut.md): freeglut's API over the window-system binding of the gl module
# (include/facet/gl/window_system.hpp), with a headless back end. Like GLU it calls GL through
# its C entry points and is not linked to facet::gl: the drop-in libglut.so.3 must reach the GL
# of libOSMesa.so.8, not a copy of its own; a program or test links both.
facet_add_module(glut
  SOURCES
    callbacks.cpp
    display_mode.cpp
    event_script.cpp
    geometry.cpp
    headless_backend.cpp
    init.cpp
    main_loop.cpp
    menus.cpp
    polyhedra.cpp
    round_shapes.cpp
    runtime.cpp
    state.cpp
    teapot.cpp
    windows.cpp
  DEPS facet::geom)
