# Benchmarks are their own binaries and never gate a build or a test run (`make bench`).
add_executable(facet_bench core_bench.cpp)
target_link_libraries(facet_bench PRIVATE facet::core facet_cli benchmark::benchmark
                                          benchmark::benchmark_main)
facet_set_warnings(facet_bench)

find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
add_executable(facet_clip_bench clip_bench.cpp)
target_link_libraries(facet_clip_bench PRIVATE facet::clip PkgConfig::POLYCLIPPING
                                               benchmark::benchmark benchmark::benchmark_main)
facet_set_warnings(facet_clip_bench)

add_executable(facet_raster_bench raster_bench.cpp)
target_link_libraries(facet_raster_bench PRIVATE facet::raster facet_cairo_reference benchmark::benchmark
                                                 benchmark::benchmark_main)
facet_set_warnings(facet_raster_bench)

# The peer program of `facet bench triangles`: the same workload through Mesa's OSMesa.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(facet_osmesa_bench osmesa_triangles.cpp)
target_link_libraries(facet_osmesa_bench PRIVATE facet_cli facet_osmesa_reference PkgConfig::OSMESA)
facet_set_warnings(facet_osmesa_bench)

add_executable(facet_texture_bench texture_bench.cpp)
target_link_libraries(facet_texture_bench PRIVATE facet::pipeline benchmark::benchmark
                                                  benchmark::benchmark_main)
facet_set_warnings(facet_texture_bench)

add_executable(facet_pipeline_bench pipeline_bench.cpp)
target_link_libraries(facet_pipeline_bench PRIVATE facet::pipeline benchmark::benchmark
                                                   benchmark::benchmark_main)
facet_set_warnings(facet_pipeline_bench)

# The GL benchmark: the client is C built against Debian's Mesa, run by facet_gl_bench on Mesa
# and on the drop-in libraries (docs/gl.md).
add_executable(facet_gl_triangles gl/gl_triangles.c)
target_link_libraries(facet_gl_triangles PRIVATE PkgConfig::OSMESA)
set_target_properties(facet_gl_triangles PROPERTIES OUTPUT_NAME gl_triangles UNITY_BUILD OFF)
add_executable(facet_gl_bench gl/gl_bench.cpp)
facet_set_warnings(facet_gl_bench)
add_dependencies(facet_gl_bench facet_gl_triangles facet_dropin)
