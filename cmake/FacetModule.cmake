# facet_add_module(NAME SOURCES ... [DEPS facet::x ...] [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
#
# Declares the library target facet_NAME with the alias facet::NAME. Public headers live in
# include/facet/NAME/, sources in src/NAME/. DEPS names the Facet modules it builds on; the
# layering rule of DESIGN.md (a module links only modules above it) is kept by listing them here.
function(facet_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # -Wno-missing-field-initializers: GCC 12 warns when a C++20 designated initializer leaves
    # members to their defaults, which is what designated initializers are for (GCC 14 and
    # Clang no longer warn there).
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion -Wno-missing-field-initializers)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # -Wno-psabi: GCC notes that eight-float vectors are passed differently with and without
      # AVX; Facet passes them only between inlined functions inside AVX2 code (lanes.hpp).
      target_compile_options(${target} PRIVATE -Wno-psabi)
    endif()
    if(FACET_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

function(facet_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(facet_${name} STATIC ${ARG_SOURCES})
  add_library(facet::${name} ALIAS facet_${name})
  target_include_directories(facet_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(facet_${name} PUBLIC ${ARG_DEPS} ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  target_compile_features(facet_${name} PUBLIC cxx_std_20)
  facet_set_warnings(facet_${name})
endfunction()
