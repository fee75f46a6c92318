# cartpole_render: offscreen rendering of saved rollouts (OSMesa llvmpipe),
# PNG frames (libpng) and MP4 video (the ffmpeg program).
#
# Link OSMesa only. libGL must not come before it on the link line: gl*
# symbols would then bind to libGL's dispatcher, which has no context, and
# every draw call would silently do nothing (tests/test_render_osmesa.cpp
# keeps a probe program linked that way to prove the runtime check catches it).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)

#
# The GL part (cartpole_render_gl) is linked only into the module
# cartpole_gl.so, which make_osmesa_renderer loads on first use
# (src/render/renderer_loader.cpp): libOSMesa pulls in LLVM, whose loading
# and static constructors cost every process start ~0.1 s, so programs that
# never render do not pay it. The white-box render tests link it directly.
# Child programs (ffmpeg) started from an argument vector and fed from a
# thread of their own: apart, so the ThreadSanitizer test links only this.
add_library(cartpole_subprocess STATIC
  src/render/async_stdin_writer.cpp
  src/render/subprocess.cpp
)
target_include_directories(cartpole_subprocess PUBLIC ${PROJECT_SOURCE_DIR}/include)
# base/child_process.h starts each child.
target_link_libraries(cartpole_subprocess PUBLIC cartpole_base PRIVATE Threads::Threads)

add_library(cartpole_render STATIC
  src/render/backdrop.cpp
  src/render/camera.cpp
  src/render/frame_sampler.cpp
  src/render/pixel_rect.cpp
  src/render/png_encode.cpp
  src/render/png_sequence_writer.cpp
  src/render/pole_shape.cpp
  src/render/render_options.cpp
  src/render/render_runs.cpp
  src/render/renderer_loader.cpp
  src/render/rig.cpp
  src/render/run_colour.cpp
  src/render/run_loader.cpp
  src/render/video_writer.cpp
  src/render/yuv420.cpp
)
# cartpole_app: run_loader reads summary.json with app/json_text.h.
target_link_libraries(cartpole_render
  PUBLIC cartpole_app cartpole_core cartpole_subprocess
  PRIVATE PkgConfig::STB PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})

add_library(cartpole_render_gl STATIC
  src/render/gl_shapes.cpp
  src/render/gl_text.cpp
  src/render/offscreen_target.cpp
  src/render/osmesa_context.cpp
  src/render/osmesa_renderer.cpp
  src/render/overlay_painter.cpp
  src/render/rig_painter.cpp
  src/render/scene_painter.cpp
)
target_link_libraries(cartpole_render_gl PUBLIC cartpole_render PkgConfig::OSMESA PRIVATE PkgConfig::STB)

add_library(cartpole_gl MODULE src/render/gl_module.cpp)
target_link_libraries(cartpole_gl PRIVATE cartpole_render_gl)
set_target_properties(cartpole_gl PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(cartpole_render PRIVATE CARTPOLE_GL_MODULE="$<TARGET_FILE:cartpole_gl>")

if(CARTPOLE_BUILD_TESTS)
  add_executable(test_render
    tests/test_render_backdrop.cpp
    tests/test_render_cli.cpp
    tests/test_render_edges.cpp
    tests/test_render_golden.cpp
    tests/test_render_options.cpp
    tests/test_render_options_note.cpp
    tests/test_render_osmesa.cpp
    tests/test_render_outputs.cpp
    tests/test_render_pixel_rect.cpp
    tests/test_render_rig.cpp
    tests/test_render_scene.cpp
    tests/test_render_support.cpp
    tests/test_render_text.cpp
    tests/test_render_yuv.cpp
  )
  target_link_libraries(test_render PRIVATE cartpole_cli cartpole_render_gl PkgConfig::STB
                                            GTest::gtest_main)
  add_dependencies(test_render cartpole_gl)
  # White-box tests of the text and overlay code use the private headers.
  target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
  # The wrong link order on purpose: libGL before libOSMesa.
  add_executable(test_render_link_probe tests/test_render_link_probe.cpp)
  target_link_libraries(test_render_link_probe PRIVATE -lGL cartpole_render_gl PkgConfig::OSMESA)
  add_dependencies(test_render test_render_link_probe)
  target_compile_definitions(test_render PRIVATE
    CARTPOLE_RENDER_LINK_PROBE="$<TARGET_FILE:test_render_link_probe>"
    CARTPOLE_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
  gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)
endif()

if(CARTPOLE_BUILD_BENCH)
  add_executable(bench_render bench/bench_render.cpp)
  target_link_libraries(bench_render PRIVATE cartpole_render PkgConfig::STB benchmark::benchmark)
  add_dependencies(bench_render cartpole_gl)
endif()
