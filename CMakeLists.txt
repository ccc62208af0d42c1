cmake_minimum_required(VERSION 3.25)
project(pcphong VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(PCPHONG_TESTS "Build the tests" ON)
option(PCPHONG_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(PCPHONG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCPHONG_MANPAGE "Build the man page pcphong(1) from the CLI's help (help2man)" ON)
option(PCPHONG_FUZZ_ONLY "Build only the libFuzzer target (clang), from the sources that need no GL or image library" OFF)

# Floating-point rules are part of the conformance contract with llvmpipe: no contraction of
# a*b+c into an FMA unless the code asks for std::fma explicitly. -fno-math-errno changes no value
# (nothing reads errno after a math call): it lets llrint and sqrt compile to one instruction
# (cvtss2si rounds to nearest even, as llrint does in the default rounding mode) instead of a
# libm call; the set-up's snap called llrintf six times a triangle (perf: 8 % of set-up, 'tiny').
set(PCPHONG_FP_FLAGS -ffp-contract=off -fno-fast-math -fno-math-errno)

if(PCPHONG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from a Debian package (scripts/bootstrap.sh). Nothing is downloaded.
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(hwy CONFIG REQUIRED)  # Google Highway: the wide shade kernel (src/cpu/shade_wide.cpp)

# The scene, the CPU pipeline and the models: no GL, no image files.
set(PCPHONG_PURE_SOURCES
  src/core/image.cpp
  src/core/frame_memory.cpp
  src/core/lighting.cpp
  src/core/shader_math.cpp
  src/core/view.cpp
  src/scene/gltf_io.cpp
  src/scene/gltf_export.cpp
  src/scene/builtin_parts.cpp
  src/scene/builtin_points_lines.cpp
  src/scene/builtin_scenes.cpp
  src/scene/builtin_textured.cpp
  src/scene/mipmap.cpp
  src/scene/scene_stats.cpp
  src/cpu/clip.cpp
  src/cpu/setup.cpp
  src/cpu/setup_wide.cpp
  src/cpu/setup_lines.cpp
  src/cpu/raster.cpp
  src/cpu/models/tw_model.cpp
  src/cpu/models/exact.cpp
  src/cpu/models/affine.cpp
  src/cpu/models/paper_polynomials.cpp
  src/cpu/models/error_bounds.cpp
  src/cpu/models/polynomial_model.cpp
  src/cpu/models/quadratic.cpp
  src/cpu/models/piecewise.cpp
  src/cpu/models/cubic.cpp
  src/cpu/models/minimax.cpp
  src/cpu/models/subdiv.cpp
  src/cpu/models/newton.cpp
  src/cpu/models/adaptive.cpp
  src/cpu/models/plane.cpp
  src/cpu/models/gouraud.cpp
  src/cpu/models/rate.cpp
  src/cpu/sensitivity.cpp
  src/cpu/chord_bound.cpp
  src/cpu/shading_plan.cpp
  src/cpu/span_stats.cpp
  src/cpu/shade.cpp
  src/cpu/texture_sample.cpp
  src/cpu/shade_inputs.cpp
  src/cpu/shade_inputs_batch.cpp
  src/cpu/shade_wide.cpp
  src/cpu/draw_list.cpp
  src/cpu/draw.cpp
  src/cpu/transform.cpp
  src/cpu/vertex_lighting.cpp
  src/cpu/worker_pool.cpp
  src/cpu/cpu_renderer.cpp
)

if(PCPHONG_FUZZ_ONLY)
  # libFuzzer target for the loader and scene building (docs/testing.md).
  find_package(PNG REQUIRED)
  find_package(JPEG REQUIRED)
  add_executable(pcphong_fuzz_loader fuzz/fuzz_loader.cpp ${PCPHONG_PURE_SOURCES} src/io/texture_files.cpp
                 src/io/png_file.cpp src/io/jpeg_file.cpp)
  target_compile_features(pcphong_fuzz_loader PRIVATE cxx_std_20)
  target_include_directories(pcphong_fuzz_loader PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(pcphong_fuzz_loader PRIVATE PCPHONG_VERSION="${PROJECT_VERSION}")
  target_compile_options(pcphong_fuzz_loader PRIVATE ${PCPHONG_FP_FLAGS} -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined -g)
  target_link_options(pcphong_fuzz_loader PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(pcphong_fuzz_loader PRIVATE glm::glm nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF hwy::hwy
                        PNG::PNG JPEG::JPEG)
  # The fuzzer's renders run the wide kernel on AVX2 only, optimised at -O1 and not instrumented
  # by ASan and UBSan: under them it took 146 s to compile (uninstrumented 19 s), the critical
  # path of ./test's fuzzing build. The fuzzer's subject is the loader and scene building; the
  # kernel's memory safety is the sanitizer build's (its Wide tests run under ASan and UBSan), its
  # equality to the scalar code on every target the release build's (tests/test_wide.cpp).
  set_source_files_properties(src/cpu/shade_wide.cpp PROPERTIES
                              COMPILE_DEFINITIONS "HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_SSE4|HWY_AVX3|HWY_AVX3_DL)"
                              COMPILE_OPTIONS "-O1;-fno-sanitize=address,undefined")
  return()
endif()

find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# EGL alone: the GL entry points are taken through eglGetProcAddress (reference/gl_functions.cpp), so
# nothing links libGL or libOpenGL (CMake's FindOpenGL insists on one of them: libopengl-dev).
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# OSMesa's header only, and optional: the library is loaded when an OSMesa context is asked for
# (reference/osmesa_context.cpp), since loading it costs 48 MB of resident memory (libLLVM). Mesa
# 25.1 removed OSMesa (Debian unstable no longer packages it); without its header the EGL path is
# the reference's only one, and --backend osmesa says so.
pkg_check_modules(OSMESA QUIET osmesa)
if(OSMESA_FOUND)
  message(STATUS "OSMesa ${OSMESA_VERSION}: --backend osmesa available")
else()
  message(STATUS "OSMesa not found: the reference renders through EGL only")
endif()
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)  # textures (src/io/jpeg_file.cpp)
# OpenEXR through pkg-config rather than its CMake package: Debian's Imath CMake package lists a
# Python module that only python3-imath installs, and CMake warns about it on every configure.
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
find_package(ZLIB REQUIRED)  # the report's inspector data (src/report/inspector_data.cpp)

# The GLSL shaders are embedded in the binary; editing them re-runs this step.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong.vert PHONG_VERT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong.frag PHONG_FRAG)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong_lighting.glsl PHONG_LIGHTING)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gouraud.vert GOURAUD_VERT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gouraud.frag GOURAUD_FRAG)
configure_file(reference/shader_sources.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS shaders/phong.vert shaders/phong.frag
             shaders/phong_lighting.glsl shaders/gouraud.vert shaders/gouraud.frag)
# The report's page, script and style sheet, likewise embedded.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/report/html/index.html REPORT_INDEX_HTML)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/report/html/report.js REPORT_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/report/html/report.css REPORT_CSS)
configure_file(src/report/html_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             src/report/html/index.html src/report/html/report.js src/report/html/report.css)

# The CPU renderer and its registration through the plug-in ABI: position-independent, since the
# affine example plug-in (examples/) links it into a shared library.
add_library(pcphong_cpu STATIC ${PCPHONG_PURE_SOURCES} src/core/plugin_abi.cpp src/cpu/cpu_plugin.cpp)
# Hidden symbols and no semantic interposition: position-independent code then costs nothing in the
# executable (calls stay direct and inlinable; callgrind counted 2-3 % more instructions per frame
# without them), and the affine plug-in exports its entry point alone.
set_target_properties(pcphong_cpu PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(pcphong_cpu PRIVATE -fno-semantic-interposition)
target_compile_features(pcphong_cpu PUBLIC cxx_std_20)
target_compile_options(pcphong_cpu PUBLIC ${PCPHONG_FP_FLAGS} -Wall -Wextra)
# -fno-trapping-math changes no value either: it only lets the compiler ignore floating-point
# exception flags, which nothing reads. The vertex loop needs it to be built of vector
# instructions: with it GCC may select between values computed for every lane (the snapped
# position of a vertex inside the view volume, 0 elsewhere) instead of branching per vertex.
set_source_files_properties(src/cpu/transform.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
target_include_directories(pcphong_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(pcphong_cpu PUBLIC PCPHONG_VERSION="${PROJECT_VERSION}")
target_link_libraries(pcphong_cpu PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE TinyGLTF::TinyGLTF hwy::hwy)

add_library(pcphong_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp
  src/report/html_report.cpp
  src/cli/renderer_registry.cpp
  src/cli/isolated_renderer.cpp
  src/cli/worker_channel.cpp
  src/cli/worker_frame.cpp
  src/cli/run_status.cpp
  src/cli/journal.cpp
  src/core/scene_wire.cpp
  src/core/plugin_renderer.cpp
  src/analysis/error_table.cpp
  src/analysis/trade.cpp
  src/analysis/timing.cpp
  src/analysis/scaling.cpp
  src/analysis/stability.cpp
  src/analysis/stability_cases.cpp
  src/report/trade_report.cpp
  src/report/inspector_data.cpp
  src/report/stability_report.cpp
  src/compare/compare.cpp
  src/compare/report.cpp
  src/io/image_io.cpp
  src/io/png_file.cpp
  src/io/jpeg_file.cpp
  src/io/texture_files.cpp
  src/io/exr_file.cpp
  reference/gl_renderer.cpp
  reference/gl_textures.cpp
  reference/gl_functions.cpp
  reference/egl_context.cpp
  reference/osmesa_context.cpp
)
target_link_libraries(pcphong_core
  PUBLIC pcphong_cpu
  PRIVATE TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG PkgConfig::OPENEXR PkgConfig::EGL ZLIB::ZLIB hwy::hwy ${CMAKE_DL_LIBS})
if(OSMESA_FOUND)
  target_include_directories(pcphong_core PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(pcphong_core PRIVATE PCPHONG_HAVE_OSMESA=1)
endif()

add_executable(pcphong
  src/cli/main.cpp
  src/cli/cmd_scenes.cpp
  src/cli/cmd_render.cpp
  src/cli/cmd_compare.cpp
  src/cli/compare_cases.cpp
  src/cli/common.cpp
  src/cli/cmd_models.cpp
  src/cli/cmd_trade.cpp
  src/cli/cmd_stability.cpp
  src/cli/cmd_conform.cpp
  src/cli/conform_results.cpp
  src/cli/cmd_diff_runs.cpp
  src/cli/cmd_bench.cpp
  src/cli/cmd_scaling.cpp
)
target_link_libraries(pcphong PRIVATE pcphong_core CLI11::CLI11)
# The report's provenance names the revision the binary was configured from.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE PCPHONG_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT PCPHONG_GIT_REVISION)
  set(PCPHONG_GIT_REVISION unknown)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.git/logs/HEAD)  # a commit or checkout re-reads the revision
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/.git/logs/HEAD)
endif()
target_compile_definitions(pcphong PRIVATE PCPHONG_GIT_REVISION="${PCPHONG_GIT_REVISION}")

# Unity builds, six sources a unit, for the harness, the CLI and the tests: most of their compile
# time is instantiating the same CLI11, nlohmann/json and gtest templates once per source. The
# renderer's own library is built a source a unit (its code generation is what the speed numbers
# measure) except under the sanitizers, where every target is a unity build. Measured on the 2-core
# VM, 2026-12-25: the sanitizer build's compiling 467 -> 272 s of CPU (2 min 25 s on two cores).
set(PCPHONG_UNITY_TARGETS pcphong pcphong_core)
if(PCPHONG_SANITIZE)
  list(APPEND PCPHONG_UNITY_TARGETS pcphong_cpu)
endif()
set_target_properties(${PCPHONG_UNITY_TARGETS} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)

# man pcphong: generated from the CLI's own help (cmake/manpage.sh), installed with the package.
if(PCPHONG_MANPAGE)
  find_program(HELP2MAN help2man REQUIRED)  # scripts/bootstrap.sh installs it; -DPCPHONG_MANPAGE=OFF to go without
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pcphong.1
                     COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cmake/manpage.sh $<TARGET_FILE:pcphong> ${CMAKE_CURRENT_BINARY_DIR}/pcphong.1
                     DEPENDS pcphong ${CMAKE_CURRENT_SOURCE_DIR}/cmake/manpage.sh
                     COMMENT "Writing the man page pcphong.1 from pcphong --help")
  add_custom_target(manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/pcphong.1)
endif()

# The plug-in ABI (include/pcphong/renderer_plugin.h): a header-only target, pcphong::plugin, for
# plug-in authors, here and once installed (cmake/install.cmake).
add_library(pcphong_plugin INTERFACE)
add_library(pcphong::plugin ALIAS pcphong_plugin)
set_target_properties(pcphong_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(pcphong_plugin INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)

# The example plug-ins, built into build/plugins/: the minimal one in C, and the affine model wrapped
# (the CPU renderer linked in, its symbols kept inside the plug-in).
add_library(flat_colour MODULE examples/flat_colour/flat_colour_plugin.c)
target_link_libraries(flat_colour PRIVATE pcphong::plugin m)
add_library(affine_plugin MODULE examples/affine/affine_plugin.cpp)
target_link_libraries(affine_plugin PRIVATE pcphong_cpu)
target_link_options(affine_plugin PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(flat_colour affine_plugin PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
set_target_properties(affine_plugin PROPERTIES OUTPUT_NAME affine)

include(cmake/install.cmake)

if(PCPHONG_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PCPHONG_BENCHMARKS)
  add_subdirectory(bench)
endif()
