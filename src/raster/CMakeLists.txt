facet_add_module(raster
  SOURCES
    arcs.cpp
    area_coverage.cpp
    canvas.cpp
    dash.cpp
    fill_pattern.cpp
    line_pattern.cpp
    path.cpp
    pixel_lists.cpp
    polygon_fill.cpp
    stroke.cpp
    supersample.cpp
  DEPS facet::core)
