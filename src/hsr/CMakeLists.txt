facet_add_module(hsr
  SOURCES
    back_face.cpp
    bsp_tree.cpp
    depth_sort.cpp
    frame.cpp
    hsr_renderer.cpp
    painter.cpp
    polygon_fill.cpp
    ray_casting.cpp
    scanline.cpp
    screen_polygon.cpp
    screen_scene.cpp
    warnock.cpp
    zbuffer.cpp
  DEPS facet::core facet::clip facet::geom)
