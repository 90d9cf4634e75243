facet_add_module(scene
  SOURCES
    hsr_scene.cpp
    mesh_sources.cpp
    scene.cpp
    scene_file.cpp
    scene_renderer.cpp
  DEPS facet::pipeline facet::geom facet::shading facet::hsr facet::proc facet::xform
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
