facet_add_module(scene
  SOURCES
    mesh_sources.cpp
    scene.cpp
    scene_file.cpp
    scene_renderer.cpp
  DEPS facet::pipeline facet::geom facet::shading facet::proc facet::xform
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
