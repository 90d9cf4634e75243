configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.hpp @ONLY)

# Everything but main(), so the tests can run the CLI in-process.
add_library(facet_cli STATIC
  cli.cpp
  bench/hsr_bench.cpp
  bench/triangle_bench.cpp
  bench/triangle_workload.cpp
  commands/bench.cpp
  commands/composite.cpp
  commands/convert.cpp
  commands/demo.cpp
  commands/draw.cpp
  commands/info.cpp
  commands/mesh.cpp
  commands/options.cpp
  commands/render.cpp
  commands/scene_input.cpp
  commands/matrix_text.cpp
  commands/trace_clip.cpp
  commands/trace_color.cpp
  commands/trace_curves.cpp
  commands/trace_hsr.cpp
  commands/trace_project.cpp
  commands/trace_raster.cpp
  commands/trace_transform.cpp
  commands/trace_view.cpp
  commands/transform_ops.cpp
  commands/view.cpp
  demos/chromaticity_diagram.cpp
  draw/clip_region.cpp
  draw/script.cpp
  draw/script_reader.cpp
  demos/demo.cpp
  demos/hsv_wheel.cpp
  demos/painter.cpp
  demos/rgb_cube.cpp
  view/viewer.cpp)
target_include_directories(facet_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(facet_cli PUBLIC facet::core facet::raster facet::clip facet::xform facet::scene facet::glut facet::gl CLI11::CLI11 nlohmann_json::nlohmann_json)
facet_set_warnings(facet_cli)

add_executable(facet main.cpp)
target_link_libraries(facet PRIVATE facet_cli)
facet_set_warnings(facet)
