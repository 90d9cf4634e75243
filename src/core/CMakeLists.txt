facet_add_module(core
  SOURCES
    any_image.cpp
    cie.cpp
    color_convert.cpp
    color_models.cpp
    dither.cpp
    file_io.cpp
    image_file.cpp
    image_limits.cpp
    palette.cpp
    pixel_format.cpp
    png.cpp
    pnm.cpp
    thread_pool.cpp
    trace.cpp
    transfer.cpp
  PUBLIC_LIBS glm::glm Threads::Threads
  PRIVATE_LIBS PNG::PNG)

# Arithmetic as written, never a product and a sum fused into one rounding where the target has
# FMA (AVX-512 code has, lanes.hpp): a usage requirement, since the lane code is in headers that
# every module and program compiles.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(facet_core PUBLIC -ffp-contract=off)
endif()
