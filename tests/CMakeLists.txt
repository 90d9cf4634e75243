include(GoogleTest)

# Helpers shared by every test binary: golden images, temporary files and the project's folders
# (compiled into paths.cpp alone: support/paths.hpp).
add_library(facet_test_support STATIC support/golden.cpp support/paths.cpp support/program_run.cpp
                                      support/temp_dir.cpp)
target_include_directories(facet_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facet_test_support PUBLIC facet::core GTest::gtest)
set_source_files_properties(support/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "FACET_GOLDEN_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/golden\";FACET_EXAMPLES_DIR=\"${PROJECT_SOURCE_DIR}/examples\";FACET_TEST_OUTPUT_DIR=\"${CMAKE_BINARY_DIR}/test-output\";FACET_BUILD_DIR=\"${CMAKE_BINARY_DIR}\"")
facet_set_warnings(facet_test_support)

# facet_add_test(NAME [THREADS] SOURCES ... LIBS ...): one test binary per module, tests
# discovered by ctest. THREADS marks a binary whose tests start threads (the renderer's workers,
# the thread pool): those alone are built and run where FACET_THREADED_TESTS_ONLY is on, which
# the ThreadSanitizer preset sets (docs/testing.md).
function(facet_add_test name)
  cmake_parse_arguments(ARG "THREADS" "" "SOURCES;LIBS" ${ARGN})
  if(FACET_THREADED_TESTS_ONLY AND NOT ARG_THREADS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} facet_test_support GTest::gtest_main)
  facet_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # A binary not marked THREADS is run once more with pthread_create replaced by a failure
  # (support/no_threads.c), so that one that starts threads cannot miss the ThreadSanitizer
  # build unnoticed. (Not under the sanitizers, whose runtimes must come first.)
  if(NOT ARG_THREADS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_test(NAME ${name}.starts_no_threads
             COMMAND ${CMAKE_COMMAND} -E env LD_PRELOAD=$<TARGET_FILE:facet_no_threads>
                     $<TARGET_FILE:${name}> --gtest_brief=1)
  endif()
endfunction()

add_library(facet_no_threads SHARED support/no_threads.c)

facet_add_test(facet_core_tests THREADS
  SOURCES
    core/any_image_test.cpp
    core/cie_test.cpp
    core/color_convert_test.cpp
    core/dither_test.cpp
    core/lanes_test.cpp
    core/color_models_test.cpp
    core/file_io_test.cpp
    core/image_compare_test.cpp
    core/image_file_test.cpp
    core/image_test.cpp
    core/palette_test.cpp
    core/png_test.cpp
    core/pnm_test.cpp
    core/rounding_test.cpp
    core/thread_pool_test.cpp
    core/trace_test.cpp
    core/transfer_test.cpp
  LIBS facet::core)


facet_add_test(facet_cli_tests THREADS
  SOURCES apps/cli_test.cpp apps/color_plate_test.cpp apps/draw_test.cpp apps/render_test.cpp apps/trace_xform_test.cpp
          apps/trace_clip_test.cpp apps/trace_curves_test.cpp apps/trace_raster_test.cpp apps/hsr_cli_test.cpp
          apps/view_test.cpp
  LIBS facet_cli)
if(TARGET facet_cli_tests)
  add_dependencies(facet_cli_tests facet)  # (view_test.cpp runs the executable)
endif()

# The real executable: exit statuses as a shell sees them.
add_test(NAME facet_exe.version COMMAND facet --version)
set_tests_properties(facet_exe.version PROPERTIES PASS_REGULAR_EXPRESSION "^facet [0-9]+\\.[0-9]+")
add_test(NAME facet_exe.usage_error COMMAND facet no-such-command)
set_tests_properties(facet_exe.usage_error PROPERTIES WILL_FAIL TRUE)
add_test(NAME facet_exe.default_render
         COMMAND facet render -o ${CMAKE_BINARY_DIR}/test-output/default-scene.png --size 160x90)
set_tests_properties(facet_exe.default_render PROPERTIES PASS_REGULAR_EXPRESSION "default-scene.png")
add_test(NAME facet_exe.default_demo
         COMMAND facet demo -o ${CMAKE_BINARY_DIR}/test-output/default.png --size 120x45)
set_tests_properties(facet_exe.default_demo PROPERTIES PASS_REGULAR_EXPRESSION "default.png")

facet_add_test(facet_xform_tests
  SOURCES
    xform/axis_rotation_test.cpp
    xform/camera_test.cpp
    xform/classical_views_test.cpp
    xform/euler_test.cpp
    xform/frame_test.cpp
    xform/inverse_test.cpp
    xform/matrix_stack_test.cpp
    xform/projection_test.cpp
    xform/quaternion_test.cpp
    xform/shadow_test.cpp
    xform/trackball_test.cpp
    xform/transform2d_test.cpp
    xform/transform3d_test.cpp
  LIBS facet::xform)

find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
facet_add_test(facet_clip_tests
  SOURCES
    clip/curve_clip_test.cpp
    clip/homogeneous_clip_test.cpp
    clip/line_clippers_test.cpp
    clip/sutherland_hodgman_test.cpp
    clip/text_clip_test.cpp
    clip/viewport_test.cpp
    clip/weiler_atherton_test.cpp
  LIBS facet::clip PkgConfig::POLYCLIPPING)

find_package(Freetype REQUIRED)
facet_add_test(facet_raster_tests
  SOURCES
    raster/arcs_test.cpp
    raster/area_coverage_test.cpp
    raster/bitmap_font_test.cpp
    raster/cairo_oracle_test.cpp
    raster/canvas_test.cpp
    raster/curves_test.cpp
    raster/dash_test.cpp
    raster/fill_pattern_test.cpp
    raster/line_style_test.cpp
    raster/outline_font_test.cpp
    raster/lines_test.cpp
    raster/polygon_fill_test.cpp
    raster/seed_fill_test.cpp
    raster/stroke_test.cpp
    raster/supersample_test.cpp
    raster/text_test.cpp
  LIBS facet::raster facet::clip facet_cairo_reference Freetype::Freetype)

facet_add_test(facet_pipeline_tests THREADS
  SOURCES
    pipeline/accumulation_buffer_test.cpp
    pipeline/convolution_test.cpp
    pipeline/cube_map_test.cpp
    pipeline/derivatives_test.cpp
    pipeline/fragment_operations_test.cpp
    pipeline/framebuffer_test.cpp
    pipeline/line_raster_test.cpp
    pipeline/multisample_test.cpp
    pipeline/osmesa_parity_test.cpp
    pipeline/pipeline_golden_test.cpp
    pipeline/primitive_assembly_test.cpp
    pipeline/depth_bounds_test.cpp
    pipeline/lane_raster_test.cpp
    pipeline/renderer_test.cpp
    pipeline/sampler_test.cpp
    pipeline/smooth_primitives_test.cpp
    pipeline/texture_environment_test.cpp
    pipeline/texture_golden_test.cpp
    pipeline/texture_parity_test.cpp
    pipeline/texture_test.cpp
    pipeline/triangle_setup_test.cpp
    pipeline/vertex_input_test.cpp
    support/pipeline_draw.cpp
  LIBS facet::pipeline facet_osmesa_reference)

# Most of its files compile the SIMD lanes of shaders of their own, which unity batches would
# compile one after another.
set_target_properties(facet_pipeline_tests PROPERTIES UNITY_BUILD OFF)

facet_add_test(facet_geom_tests SOURCES geom/adaptive_tessellation_test.cpp geom/bezier_patch_test.cpp geom/bspline_test.cpp
  geom/bspline_surface_test.cpp
  geom/curves_test.cpp geom/splines_test.cpp geom/evaluators_test.cpp
  geom/normals_test.cpp geom/polygon_tessellation_test.cpp
  geom/obj_reader_test.cpp geom/quadrics_test.cpp
  geom/subdivision_surfaces_test.cpp geom/mesh_files_test.cpp
  LIBS facet::geom facet::xform)
facet_add_test(facet_shading_tests THREADS SOURCES shading/fog_test.cpp shading/lighting_test.cpp
  shading/lit_shaders_test.cpp shading/texture_mapping_test.cpp
  shading/bump_mapping_test.cpp shading/environment_mapping_test.cpp shading/shadow_map_test.cpp
  shading/projector_test.cpp shading/textured_shaders_test.cpp
  LIBS facet::shading facet::xform facet_osmesa_reference)
facet_add_test(facet_hsr_tests SOURCES hsr/hsr_test.cpp LIBS facet::hsr)
facet_add_test(facet_proc_tests SOURCES proc/sierpinski_gasket_test.cpp LIBS facet::proc)
facet_add_test(facet_scene_tests THREADS SOURCES scene/scene_file_test.cpp scene/scene_renderer_test.cpp
  LIBS facet::scene)

# GLSL: the compiler, its interpreter and its JIT, shader by shader.
facet_add_test(facet_glsl_tests SOURCES glsl/compile_test.cpp glsl/elementary_test.cpp
                                        glsl/interpreter_test.cpp glsl/jit_test.cpp
  LIBS facet::glsl)

# GL: C programs built against Debian's Mesa (gl/programs/), run on Mesa and on the drop-in
# libraries by gl_programs_test.cpp; the context's own tests run in this process.
add_subdirectory(gl/programs)
facet_add_test(facet_gl_tests THREADS
  SOURCES gl/context_test.cpp gl/framebuffer_objects_test.cpp gl/gl_programs_test.cpp
          gl/imaging_test.cpp gl/shader_objects_test.cpp
          gl/window_system_test.cpp
  LIBS facet::gl facet::glu)
if(TARGET facet_gl_tests)
  add_dependencies(facet_gl_tests facet_dropin facet_gl_programs)
endif()

# GLUT: the runtime in this process, and programs built against Debian's freeglut (the texts'
# in examples/glut/ and, with GLEW, examples/glsl/; others in glut/programs/) run through the
# drop-in libglut.
add_subdirectory(glut/programs)
facet_add_test(facet_glut_tests THREADS
  SOURCES glut/runtime_test.cpp glut/shapes_test.cpp glut/stroke_font_test.cpp
          glut/glut_programs_test.cpp
  LIBS facet::glut facet::gl)
if(TARGET facet_glut_tests)
  add_dependencies(facet_glut_tests facet_dropin facet_glut_programs facet_glut_examples
                   facet_glut_shader_programs facet_glsl_examples)
endif()
