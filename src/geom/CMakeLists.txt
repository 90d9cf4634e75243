facet_add_module(geom
  SOURCES
    bezier.cpp
    bspline.cpp
    builtin_meshes.cpp
    cubic_basis.cpp
    mesh.cpp
    normals.cpp
    obj_reader.cpp
    polynomial_eval.cpp
  DEPS facet::core)
