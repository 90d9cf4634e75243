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

# facet_add_c_programs(TARGET PREFIX P OUTPUT_DIR DIR LIBS ... PROGRAMS ...)
#
# C programs compiled against the system's headers and linked with the system's libraries (LIBS),
# as a user builds them, one executable per PROGRAM.c in the calling folder, named PROGRAM in
# DIR (targets P<PROGRAM>), all built by the custom target TARGET: the GL and GLUT programs the
# tests run on Mesa or freeglut and, through the drop-in libraries, on Facet.
function(facet_add_c_programs target)
  cmake_parse_arguments(ARG "" "PREFIX;OUTPUT_DIR" "LIBS;PROGRAMS" ${ARGN})
  add_custom_target(${target})
  foreach(program IN LISTS ARG_PROGRAMS)
    set(executable ${ARG_PREFIX}${program})
    add_executable(${executable} ${program}.c)
    target_link_libraries(${executable} PRIVATE ${ARG_LIBS})
    target_compile_options(${executable} PRIVATE -Wall -Wextra)
    set_target_properties(${executable} PROPERTIES
      OUTPUT_NAME ${program}
      RUNTIME_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIR}
      UNITY_BUILD OFF)
    add_dependencies(${target} ${executable})
  endforeach()
endfunction()
