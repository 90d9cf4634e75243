facet_add_module(clip
  SOURCES
    clip_window.cpp
    cohen_sutherland.cpp
    cyrus_beck.cpp
    liang_barsky.cpp
    midpoint_subdivision.cpp
    nicholl_lee_nicholl.cpp
    sutherland_hodgman.cpp
    viewport.cpp
    weiler_atherton.cpp
  DEPS facet::core)
