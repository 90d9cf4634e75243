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
