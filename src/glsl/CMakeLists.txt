# The GLSL compiler: glslang's front end, Facet's IR, its interpreter and its LLVM JIT, linked
# programs and the draw that runs them on the pipeline (docs/glsl.md).
facet_add_module(glsl
  SOURCES
    builder.cpp
    compile.cpp
    executable.cpp
    interpreter.cpp
    ir.cpp
    jit.cpp
    lower.cpp
    passes.cpp
    program.cpp
    program_draw.cpp
    program_stages.cpp
    program_stages_avx2.cpp
    program_stages_avx512.cpp
    program_stages_sse.cpp
  DEPS facet::pipeline
  PRIVATE_LIBS glslang::glslang glslang::glslang-default-resource-limits facet_llvm)
# The JIT includes LLVM's headers, heavy and full of names: compiled on its own.
set_source_files_properties(jit.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The rasterizers of the programs' shaders, one file per SIMD form, compiled in parallel.
set_source_files_properties(program_stages.cpp program_stages_avx2.cpp program_stages_avx512.cpp
                            program_stages_sse.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# glslang is built without RTTI: UBSan's vptr check, which needs every polymorphic type's
# typeinfo, cannot check its tree's classes (and would leave them unresolved at link time).
target_compile_options(facet_glsl PRIVATE -fno-sanitize=vptr)
