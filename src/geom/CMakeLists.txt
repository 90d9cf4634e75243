facet_add_module(geom
  SOURCES
    adaptive_tessellation.cpp
    bezier.cpp
    bezier_patch.cpp
    bspline.cpp
    bspline_surface.cpp
    builtin_meshes.cpp
    continuity.cpp
    cubic_basis.cpp
    interpolating_splines.cpp
    mesh.cpp
    mesh_file.cpp
    normals.cpp
    obj_reader.cpp
    obj_writer.cpp
    ply_file.cpp
    evaluators.cpp
    half_edge_mesh.cpp
    parametric_surface.cpp
    polygon_tessellation.cpp
    polygon_mesh.cpp
    polynomial_eval.cpp
    quadric.cpp
    quadric_meshes.cpp
    sphere_subdivision.cpp
    subdivision_curves.cpp
    subdivision_surfaces.cpp
    tangents.cpp
    teapot.cpp
  DEPS facet::core)

# The teapot's patches, compiled in so that the default scene needs no file.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/teapot.bpt)
file(READ ${PROJECT_SOURCE_DIR}/data/teapot.bpt FACET_TEAPOT_BPT)
configure_file(teapot_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp @ONLY)
target_sources(facet_geom PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp)
