facet_add_module(geom
  SOURCES
    builtin_meshes.cpp
    mesh.cpp
    normals.cpp
    obj_reader.cpp
  DEPS facet::core)
