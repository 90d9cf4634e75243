facet_add_module(xform
  SOURCES
    axis_rotation.cpp
    camera.cpp
    classical_views.cpp
    euler.cpp
    frame.cpp
    inverse.cpp
    matrix_stack.cpp
    projection.cpp
    quaternion.cpp
    shadow.cpp
    trackball.cpp
    transform2d.cpp
    transform3d.cpp
  DEPS facet::core)
