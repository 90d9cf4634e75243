# GLU 1.3 on top of GL's C API: it calls the gl* entry points, as a program does, so the
# drop-in libGLU.so.1 works over whichever GL the program runs on.
facet_add_module(glu
  SOURCES
    matrix.cpp
    mipmaps.cpp
    nurbs.cpp
    quadrics.cpp
    strings.cpp
    tessellator.cpp
  DEPS facet::geom facet::clip
  PUBLIC_LIBS glm::glm)
# Its quadrics draw Facet's quadric meshes (facet::geom). (Not linked to facet::gl: the drop-in libGLU.so.1 must call the GL of libOSMesa.so.8, not a
# copy of its own; a program or test links both.)
