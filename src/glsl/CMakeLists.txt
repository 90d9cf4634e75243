# The GLSL compiler: glslang's front end, Facet's IR, its interpreter (docs/glsl.md).
facet_add_module(glsl
  SOURCES
    builder.cpp
    compile.cpp
    interpreter.cpp
    ir.cpp
    lower.cpp
    passes.cpp
  DEPS facet::core
  PRIVATE_LIBS glslang::glslang glslang::glslang-default-resource-limits)
