facet_add_module(clip
  SOURCES
    clip_window.cpp
    cohen_sutherland.cpp
    curve_clip.cpp
    cyrus_beck.cpp
    liang_barsky.cpp
    midpoint_subdivision.cpp
    nicholl_lee_nicholl.cpp
    sutherland_hodgman.cpp
    text_clip.cpp
    viewport.cpp
    weiler_atherton.cpp
  DEPS facet::core)
