# Reference renderers from Debian that tests and benchmarks compare Facet against.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(facet_cairo_reference STATIC cairo_reference.cpp)
target_include_directories(facet_cairo_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facet_cairo_reference PUBLIC facet::raster PRIVATE PkgConfig::CAIRO)
facet_set_warnings(facet_cairo_reference)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(facet_osmesa_reference STATIC osmesa_phong.cpp osmesa_reference.cpp osmesa_textures.cpp)
target_include_directories(facet_osmesa_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facet_osmesa_reference PUBLIC facet::shading glm::glm PRIVATE PkgConfig::OSMESA)
facet_set_warnings(facet_osmesa_reference)
