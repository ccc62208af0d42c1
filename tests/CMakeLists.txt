find_package(GTest CONFIG REQUIRED)

add_executable(pcphong_tests
  test_raster.cpp
  test_clip.cpp
  test_interpolate.cpp
  test_models.cpp
  test_bounds.cpp
  test_chord_bound.cpp
  test_shading_plan.cpp
  test_lighting.cpp
  test_gltf.cpp
  test_textures.cpp
  test_builtin.cpp
  test_compare.cpp
  test_lines.cpp
  test_mesa.cpp
  test_shader_math.cpp
  test_conform.cpp
  test_wide.cpp
  test_worker_pool.cpp
  test_cli.cpp
  test_plugin.cpp
  test_runner.cpp
  test_frame_memory.cpp
)
target_link_libraries(pcphong_tests PRIVATE pcphong_core GTest::gtest_main)
set_target_properties(pcphong_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)  # as the CLI's (CMakeLists.txt)

# Plug-ins that each break one rule of the ABI (plugins/bad_plugin.c), and one that breaks none.
set(PCPHONG_BAD_PLUGINS good version1 alpha_coverage abi no_entry create render size nan depth coverage name)
foreach(kind ${PCPHONG_BAD_PLUGINS})
  add_library(bad_${kind} MODULE plugins/bad_plugin.c)
  target_link_libraries(bad_${kind} PRIVATE pcphong::plugin)
  string(TOUPPER ${kind} define)
  target_compile_definitions(bad_${kind} PRIVATE BAD_${define})
  set_target_properties(bad_${kind} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  add_dependencies(pcphong_tests bad_${kind})
endforeach()
# A renderer that misbehaves on purpose (plugins/misbehaving_plugin.cpp): pcphong's exact CPU
# renderer, crashing, hanging or leaking on its third render, with a frame of the wrong size,
# flaky, or wrong on one scene, as its options misbehave= and spoil= say.
add_library(misbehaving MODULE plugins/misbehaving_plugin.cpp)
target_link_libraries(misbehaving PRIVATE pcphong_cpu)
target_link_options(misbehaving PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(misbehaving PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_dependencies(pcphong_tests misbehaving)
add_dependencies(pcphong_tests affine_plugin flat_colour)
# Tests and benchmarks read third-party scenes from ../shared/scenes; they skip, saying so,
# when it is absent.
get_filename_component(PCPHONG_SHARED_SCENES "${PROJECT_SOURCE_DIR}/../shared/scenes" ABSOLUTE)
target_compile_definitions(pcphong_tests PRIVATE PCPHONG_SHARED_SCENES="${PCPHONG_SHARED_SCENES}"
                                                PCPHONG_BINARY="$<TARGET_FILE:pcphong>"
                                                PCPHONG_TEST_PLUGINS="${CMAKE_CURRENT_BINARY_DIR}/plugins"
                                                PCPHONG_AFFINE_PLUGIN="$<TARGET_FILE:affine_plugin>"
                                                PCPHONG_FLAT_PLUGIN="$<TARGET_FILE:flat_colour>"
                                                PCPHONG_HAVE_OSMESA=$<BOOL:${OSMESA_FOUND}>)
add_dependencies(pcphong_tests pcphong)
include(GoogleTest)
gtest_discover_tests(pcphong_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Conformance against live Mesa (issue: the CPU rasterizer): every verdict must be PASS.
foreach(model exact affine)
  add_test(NAME conformance.builtin.${model}
           COMMAND pcphong compare builtin --model ${model} --out ${CMAKE_BINARY_DIR}/conformance/builtin-${model})
  set_tests_properties(conformance.builtin.${model} PROPERTIES LABELS conformance)
endforeach()

# The zero-noise baseline (issue: agree with llvmpipe to the bit): llvmpipe's own formulation of
# interpolation, with its shader arithmetic and depth planes, must equal Mesa on every pixel, at
# both sizes. --hardfail 0 and --coverpercent 0 make any differing pixel a failure.
set(PCPHONG_IDENTICAL --fail 0 --warn 0 --hardfail 0 --coverpercent 0)
foreach(size 640x480 1920x1080)
  add_test(NAME identical.builtin.plane.${size}
           COMMAND pcphong compare builtin --model plane --size ${size} ${PCPHONG_IDENTICAL}
                   --out ${CMAKE_BINARY_DIR}/conformance/builtin-plane-${size})
  add_test(NAME identical.builtin.plane-noperspective.${size}
           COMMAND pcphong compare builtin --model plane-noperspective --against noperspective --size ${size}
                   ${PCPHONG_IDENTICAL})
  # The second zero-noise baseline: gouraud (lit at the vertices) against its Mesa twin
  # (shaders/gouraud.vert), every pixel.
  add_test(NAME identical.builtin.gouraud.${size}
           COMMAND pcphong compare builtin --model gouraud --against gouraud --size ${size} ${PCPHONG_IDENTICAL})
  set_tests_properties(identical.builtin.gouraud.${size} PROPERTIES LABELS conformance)
  # The same baseline on the textured scenes drawn by name, not in builtin (whose checker and
  # vertex-colours hold the base colour textures and colours): alphaMode MASK's discards, BLEND's
  # blending (alpha-blend), and the metallic-roughness, occlusion (second coordinates) and emissive
  # textures of textured-corridor, and normal-mapped's normal textures, every pixel
  # (cpu/texture_sample.cpp is llvmpipe's sampler step for step).
  foreach(scene alpha-mask alpha-blend textured-corridor normal-mapped)
    add_test(NAME identical.textured.${scene}.plane.${size}
             COMMAND pcphong compare ${scene} --model plane --size ${size} ${PCPHONG_IDENTICAL})
    add_test(NAME identical.textured.${scene}.plane-noperspective.${size}
             COMMAND pcphong compare ${scene} --model plane-noperspective --against noperspective
                     --size ${size} ${PCPHONG_IDENTICAL})
    set_tests_properties(identical.textured.${scene}.plane.${size} identical.textured.${scene}.plane-noperspective.${size}
                         PROPERTIES LABELS conformance)
    # gouraud with material inputs: the light sums at the vertices, the coefficients per pixel
    # (shaders/phong.vert, LIT_VERTICES). At one size: the Khronos gates draw it at 1920x1080.
    if(size STREQUAL "640x480")
      add_test(NAME identical.textured.${scene}.gouraud.${size}
               COMMAND pcphong compare ${scene} --model gouraud --against gouraud --size ${size} ${PCPHONG_IDENTICAL})
      set_tests_properties(identical.textured.${scene}.gouraud.${size} PROPERTIES LABELS conformance)
    endif()
  endforeach()
  # shells (98,400 triangles, spans of a few pixels, 2.3x overdraw), drawn by name: plane on every
  # pixel, exact within 1 LSB. compare records triangle ids, so its frames take the row-by-row
  # path; the rows shaded together (shade_wide_rows-inl.h: render, bench) equal it bit for bit
  # (Wide.SmallTrianglesRowsTogetherEqualTheScalarCode).
  add_test(NAME identical.shells.plane.${size}
           COMMAND pcphong compare shells --model plane --size ${size} ${PCPHONG_IDENTICAL})
  add_test(NAME conformance.shells.exact.hardfail1.${size}
           COMMAND pcphong compare shells --model exact --size ${size} --hardfail 1)
  set_tests_properties(identical.shells.plane.${size} conformance.shells.exact.hardfail1.${size} PROPERTIES LABELS conformance)
  # Points and lines (llvmpipe's rules, docs/points-and-lines.md), lit and unlit, clipped: every
  # pixel, both baselines.
  add_test(NAME identical.points-and-lines.plane.${size}
           COMMAND pcphong compare points-and-lines --model plane --size ${size} ${PCPHONG_IDENTICAL})
  add_test(NAME identical.points-and-lines.plane-noperspective.${size}
           COMMAND pcphong compare points-and-lines --model plane-noperspective --against noperspective
                   --size ${size} ${PCPHONG_IDENTICAL})
  add_test(NAME identical.points-and-lines.gouraud.${size}
           COMMAND pcphong compare points-and-lines --model gouraud --against gouraud --size ${size} ${PCPHONG_IDENTICAL})
  set_tests_properties(identical.points-and-lines.plane.${size} identical.points-and-lines.plane-noperspective.${size}
                       identical.points-and-lines.gouraud.${size} PROPERTIES LABELS conformance)
  # exact (paper eq. 4 along spans): no pixel more than 1 LSB from Mesa smooth.
  add_test(NAME conformance.builtin.exact.hardfail1.${size}
           COMMAND pcphong compare builtin --model exact --size ${size} --hardfail 1)
  set_tests_properties(identical.builtin.plane.${size} identical.builtin.plane-noperspective.${size}
                       conformance.builtin.exact.hardfail1.${size} PROPERTIES LABELS conformance)
endforeach()
# exact and affine on alpha-blend, textured-corridor and points-and-lines: no pixel beyond its
# bound, whose terms take in what a pixel is blended over and every texture it reads
# (docs/textures.md, "The bound"), and the unlit colours of lines and points.
foreach(scene alpha-blend textured-corridor normal-mapped)
  foreach(model exact affine)
    add_test(NAME conformance.textured.${model}.${scene}
             COMMAND pcphong compare ${scene} --model ${model} --bounds --failpercent 0)
    set_tests_properties(conformance.textured.${model}.${scene} PROPERTIES LABELS conformance)
  endforeach()
endforeach()
# The double reference on a textured scene: judged by the thresholds (it records no bound), its
# reads within 1 LSB of llvmpipe's on every camera (docs/textures.md, "Why exact is not 99.95 %").
add_test(NAME conformance.textured.exact-double.checker
         COMMAND pcphong compare checker --model exact --precision double --failpercent 0)
set_tests_properties(conformance.textured.exact-double.checker PROPERTIES LABELS conformance)
foreach(model exact affine)
  add_test(NAME conformance.points-and-lines.${model}
           COMMAND pcphong compare points-and-lines --model ${model} --bounds --failpercent 0)
  set_tests_properties(conformance.points-and-lines.${model} PROPERTIES LABELS conformance)
endforeach()
# The identity gate bites: exact, 1 LSB off on a few pixels of spheres, fails it (exit code 2).
string(REPLACE ";" " " identical_flags "${PCPHONG_IDENTICAL}")
add_test(NAME discrimination.identity_gate.exact.spheres
         COMMAND sh -c "$<TARGET_FILE:pcphong> compare spheres --model exact ${identical_flags}; test $? -eq 2")
set_tests_properties(discrimination.identity_gate.exact.spheres PROPERTIES LABELS conformance)
# And gouraud's gate tells Gouraud from Phong: against Mesa smooth it fails (exit code 2).
add_test(NAME discrimination.identity_gate.gouraud.spheres
         COMMAND sh -c "$<TARGET_FILE:pcphong> compare spheres --model gouraud --against smooth ${identical_flags}; test $? -eq 2")
set_tests_properties(discrimination.identity_gate.gouraud.spheres PROPERTIES LABELS conformance)

set(KHRONOS "${PCPHONG_SHARED_SCENES}/khronos")
if(EXISTS "${KHRONOS}")
  file(GLOB khronos_dirs LIST_DIRECTORIES true "${KHRONOS}/*")
  foreach(dir ${khronos_dirs})
    file(GLOB scene_files "${dir}/*.gltf" "${dir}/*.glb")
    foreach(f ${scene_files})
      get_filename_component(name ${f} NAME_WE)
      # VC's textures are high-contrast and partly nearest-filtered: a rounding-sized difference of
      # uv from llvmpipe's lands a read on a neighbouring texel (up to 91 LSB on 0.004 % of its
      # pixels under exact, 2026-12-24). There each pixel is judged against its bound, whose
      # texture term is that neighbourhood's range (docs/textures.md), with no pixel allowed
      # beyond it.
      set(gate --hardfail 1)
      if(name STREQUAL "VC")
        set(gate --bounds --failpercent 0)
      endif()
      foreach(model exact affine)
        add_test(NAME conformance.khronos.${model}.${name}
                 COMMAND pcphong compare ${f} --model ${model} ${gate}
                         --out ${CMAKE_BINARY_DIR}/conformance/khronos-${model})
        set_tests_properties(conformance.khronos.${model}.${name} PROPERTIES LABELS conformance)
      endforeach()
      add_test(NAME identical.khronos.plane.${name} COMMAND pcphong compare ${f} --model plane ${PCPHONG_IDENTICAL})
      add_test(NAME identical.khronos.plane-1080p.${name}
               COMMAND pcphong compare ${f} --model plane --size 1920x1080 ${PCPHONG_IDENTICAL})
      add_test(NAME identical.khronos.gouraud.${name}
               COMMAND pcphong compare ${f} --model gouraud --against gouraud --size 1920x1080 ${PCPHONG_IDENTICAL})
      set_tests_properties(identical.khronos.plane.${name} identical.khronos.plane-1080p.${name} identical.khronos.gouraud.${name}
                           PROPERTIES LABELS conformance)
    endforeach()
  endforeach()
else()
  add_test(NAME conformance.khronos
           COMMAND sh -c "echo 'SKIPPED: ${KHRONOS} is absent, the Khronos conformance runs were not made'; exit 77")
  set_tests_properties(conformance.khronos PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Every approximation against Mesa smooth stays within its own analytic bound (per pixel:
# fail + floor(bound), cpu/sensitivity.h); adaptive's bound is its TOL wherever it did not divide.
set(PCPHONG_APPROXIMATIONS quadratic piecewise cubic subdiv:8 subdiv:16 newton minimax:2 minimax:3 minimax:4 adaptive:0.5)
foreach(model ${PCPHONG_APPROXIMATIONS})
  string(REPLACE ":" "_" tag ${model})
  add_test(NAME bounds.builtin.${tag} COMMAND pcphong compare builtin --model ${model} --bounds)
  set_tests_properties(bounds.builtin.${tag} PROPERTIES LABELS conformance)
  if(EXISTS "${KHRONOS}")
    add_test(NAME bounds.khronos.${tag} COMMAND pcphong compare ${KHRONOS} --model ${model} --bounds)
    set_tests_properties(bounds.khronos.${tag} PROPERTIES LABELS conformance)
  endif()
endforeach()

# Numerical extremes (issue: stability): every case of `pcphong stability`, one test each.
foreach(case near-1e-6 far-near-1e9 infinite-far h-1e6 corridor-horizon clip-3e4w clip-edges-0.01 eye-plane
             viewport-offcentre viewport-small slivers subpixel huge-triangles scale-1e-4 scale-1e6 bad-normals
             nan-positions)
  add_test(NAME stability.${case} COMMAND pcphong stability --case ${case})
  set_tests_properties(stability.${case} PROPERTIES LABELS stability)
endforeach()
add_test(NAME stability.every_case_is_listed
         COMMAND sh -c "test $($<TARGET_FILE:pcphong> stability --list | wc -l) -eq 17")

# The harness must discriminate: affine against smooth fails (exit code 2, not a crash or an
# error) on the perspective scenes.
foreach(scene grazing corridor horizon)
  add_test(NAME discrimination.affine_vs_smooth.${scene}
           COMMAND sh -c "$<TARGET_FILE:pcphong> compare ${scene} --model affine --against smooth --camera first; test $? -eq 2")
  set_tests_properties(discrimination.affine_vs_smooth.${scene} PROPERTIES LABELS conformance)
endforeach()

# The report in a real browser (Debian's chromium, which ./test installs): conform writes a report
# of three models on two scenes with every job, the page checks itself (images decode, one row per
# case, the overview's columns and no timing among them, every section shows its job's table,
# flicker swaps, the inspector shows the comparison's values at its worst pixel) and two screenshots are
# saved beside this test's output: report-screenshot.png (a case) and report-screenshot-overview.png.
find_package(Python3 COMPONENTS Interpreter)  # not REQUIRED: without it this one test fails, saying why
if(NOT Python3_FOUND)
  set(Python3_EXECUTABLE python3)
endif()
add_test(NAME report.browser
         COMMAND sh -c "$<TARGET_FILE:pcphong> conform spheres corridor --models plane,exact,cubic --repeat 1 \
                        --out ${CMAKE_BINARY_DIR}/report-test > ${CMAKE_BINARY_DIR}/report-test.log 2>&1; \
                        test $? -le 1 || { cat ${CMAKE_BINARY_DIR}/report-test.log; exit 1; }; \
                        ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/report_browser_test.py \
                        ${CMAKE_BINARY_DIR}/report-test/report ${CMAKE_BINARY_DIR}/report-screenshot.png")
set_tests_properties(report.browser PROPERTIES LABELS report TIMEOUT 300)

# Plug-ins from the command line (tests/plugin_cli_test.sh) and from an installed package
# (tests/install_test.sh: cmake --install, an out-of-tree build against find_package(pcphong) and
# pkg-config, the installed CLI's compare, cpack -G DEB).
add_test(NAME plugin.cli COMMAND ${PROJECT_SOURCE_DIR}/tests/plugin_cli_test.sh $<TARGET_FILE:pcphong>
                                 ${CMAKE_CURRENT_BINARY_DIR}/plugins ${CMAKE_BINARY_DIR}/plugins)
add_test(NAME plugin.install COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Isolation and the runner (tests/isolation_test.sh): misbehaving plug-ins in workers, baselines,
# retries, resume after SIGKILL and SIGINT, diff-runs.
add_test(NAME plugin.isolation COMMAND ${PROJECT_SOURCE_DIR}/tests/isolation_test.sh $<TARGET_FILE:pcphong>
                                       ${CMAKE_CURRENT_BINARY_DIR}/plugins)
set_tests_properties(plugin.cli plugin.install plugin.isolation PROPERTIES LABELS plugin TIMEOUT 300)

# The newcomer test (tests/readme_test.py): README.md at most 300 lines, every link of README.md,
# CHANGELOG.md and docs/ resolves, and every command of the README's sh blocks runs as shown.
add_test(NAME readme.newcomer COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/readme_test.py
                                      ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(readme.newcomer PROPERTIES LABELS newcomer TIMEOUT 600)

# A fresh configure prints no CMake warning the user did not cause (the newcomer's first screen).
add_test(NAME newcomer.configure_without_warnings
         COMMAND sh -c "d=$(mktemp -d) && cmake -S ${PROJECT_SOURCE_DIR} -B $d/build -G Ninja > $d/log 2>&1; rc=$?; \
                        if [ $rc -ne 0 ] || grep -Eq 'CMake (Deprecation )?Warning' $d/log; then cat $d/log; rm -rf $d; exit 1; fi; rm -rf $d")
set_tests_properties(newcomer.configure_without_warnings PROPERTIES LABELS newcomer TIMEOUT 300)

