find_package(Freetype REQUIRED)

facet_add_module(raster
  SOURCES
    arcs.cpp
    area_coverage.cpp
    bitmap_font.cpp
    canvas.cpp
    dash.cpp
    fill_pattern.cpp
    line_pattern.cpp
    outline_font.cpp
    path.cpp
    pixel_lists.cpp
    polygon_fill.cpp
    stroke.cpp
    supersample.cpp
    text.cpp
  DEPS facet::core
  PRIVATE_LIBS Freetype::Freetype)
