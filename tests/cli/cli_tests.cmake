# Tests of the ptvk binary itself: real files, real scenes, and bad input
# that must fail with a clear message naming the file and place.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(SHARED ${PTVK_SHARED_DATA_DIR})
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes)
# Labels: cli, and vulkan for the subcommands that open a device (the
# sync-validation run selects -L vulkan), whether or not the run gets there.
function(ptvk_cli_labels out command)
  set(labels cli ${ARGN})
  if(command MATCHES "^(render|bench|ab|stress|explore|devices)$")
    list(APPEND labels vulkan)
  endif()
  set(${out} "${labels}" PARENT_SCOPE)
endfunction()
function(ptvk_cli name kind regex command)
  add_test(NAME cli_${name} COMMAND ${EXPECT} ${kind} "${regex}" -- $<TARGET_FILE:ptvk> ${command} ${ARGN})
  ptvk_cli_labels(labels ${command})
  set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300 LABELS "${labels}")
endfunction()
# The same for a test that needs the outside data file `data` (a path under
# ${SHARED}): skipped, saying so, when it is missing.
function(ptvk_cli_data name data kind regex command)
  add_test(NAME cli_${name} COMMAND ${PTVK_NEED_DATA} ${SHARED}/${data} -- ${EXPECT} ${kind} "${regex}" --
           $<TARGET_FILE:ptvk> ${command} ${ARGN})
  ptvk_cli_labels(labels ${command} shared-data)
  set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77
                       LABELS "${labels}")
endfunction()

ptvk_cli_data(info_spx spx/spx.inp ok "tets: +12936.*" info ${SHARED}/spx/spx.inp)
ptvk_cli_data(info_spx_degenerate spx/spx.inp ok "degenerate: +1 " info ${SHARED}/spx/spx.inp)
ptvk_cli(info_default_scene ok "tets: +82944" info ${CMAKE_SOURCE_DIR}/scenes/default.json)
ptvk_cli(info_missing_file fail "nope.off: cannot open" info ${CMAKE_CURRENT_BINARY_DIR}/nope.off)
ptvk_cli(scene_unknown_key fail "unknown_key.json: \\$\\.camera\\.fovy: unknown key" info ${BAD}/unknown_key.json)
ptvk_cli(scene_bad_json fail "bad_json.json:4: invalid JSON" info ${BAD}/bad_json.json)
ptvk_cli(scene_bad_version fail "unsupported scene version 2" info ${BAD}/bad_version.json)
ptvk_cli(scene_missing_mesh fail "cannot find 'no/such/mesh.inp'" info ${BAD}/missing_mesh.json)
ptvk_cli(scene_set_override ok "tets: +750" info ${CMAKE_SOURCE_DIR}/scenes/default.json --set mesh.generator.cells=[5,5,5])
ptvk_cli(scene_set_unknown fail "\\$\\.mesh\\.generator\\.cels: unknown key" info ${CMAKE_SOURCE_DIR}/scenes/default.json --set mesh.generator.cels=[5,5,5])
ptvk_cli(unknown_command fail "unknown command" frobnicate)
ptvk_cli(render_bad_frames fail "--frames needs an integer" render ${CMAKE_SOURCE_DIR}/scenes/default.json --frames abc)
ptvk_cli(render_bad_sorter fail "default.json: \\$\\.render\\.sort: bad sorter .quick." render ${CMAKE_SOURCE_DIR}/scenes/default.json --set render.sort=quick -o ${CMAKE_CURRENT_BINARY_DIR}/x.png)
ptvk_cli(render_bad_device fail "matches no Vulkan device" render ${CMAKE_SOURCE_DIR}/scenes/default.json --device NoSuchGPU -o ${CMAKE_CURRENT_BINARY_DIR}/x.png)
# Exodus II through the CLI: the fuzz seed (written by tests/unit/ExodusTestWriter.hpp:
# hex, shell, wedge, pyramid and tet blocks, nodal "t" and element "p").
ptvk_cli(info_exodus ok "tets: +11$" info ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/exodus/mixed_64bit.exo)
ptvk_cli(info_exodus_scalars ok "scalars: +t\\* p$" info ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/exodus/mixed_64bit.exo)
ptvk_cli(render_exodus ok "wrote .*exodus.png" render ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/exodus_mixed.json
         --validate -o ${CMAKE_CURRENT_BINARY_DIR}/exodus.png)
ptvk_cli(info_exodus_time_step fail "time step 5 was asked for, but the file has 2 \\(0\\.\\.1\\)" info ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/exodus_mixed.json --set mesh.time_step=5)
ptvk_cli(info_bad_mesh_file fail "bad_index.off:[0-9]+:" info ${CMAKE_CURRENT_SOURCE_DIR}/data/off/bad_index.off)
# ptvk ab: two variants of one scene, frame by frame in one run. A variant
# that changes the image must show a difference (a tool that rendered A
# twice would not); one that leaves it alone (screen regions are exact)
# must show the same image (one that mixed the pairs' cameras would not).
set(AB_SMALL --set image.width=64 --set image.height=64 --set camera.orbit.frames=3 --set camera.orbit.degrees=90
    --frames 3 --validate)
ptvk_cli(ab_colouring_differs ok "last frame: max abs difference [0-9]" ab ${CMAKE_SOURCE_DIR}/scenes/default.json
         --b render.colouring=average ${AB_SMALL})
ptvk_cli(ab_regions_same_image ok "last frame: the same image bit for bit" ab ${CMAKE_SOURCE_DIR}/scenes/default.json
         --b render.screen_regions=false ${AB_SMALL})
ptvk_cli(ab_pairs_counted ok "B - A per pair: median [-+][0-9.]+ ms.* of 2$" ab ${CMAKE_SOURCE_DIR}/scenes/default.json
         --b render.sort=bucket:8 ${AB_SMALL})
ptvk_cli(ab_json ok "wrote .*ab_report.json" ab ${CMAKE_SOURCE_DIR}/scenes/default.json --b render.sort=bucket:8
         ${AB_SMALL} -o ${CMAKE_CURRENT_BINARY_DIR}/ab_report.json)
ptvk_cli(ab_needs_b fail "ab needs at least one --b" ab ${CMAKE_SOURCE_DIR}/scenes/default.json)
ptvk_cli(ab_b_without_value fail "--b needs key.path=value" ab ${CMAKE_SOURCE_DIR}/scenes/default.json --b render.sort)
ptvk_cli(ab_b_mesh fail "the variants share A's mesh" ab ${CMAKE_SOURCE_DIR}/scenes/default.json --b mesh.generator.cells=[4,4,4])
ptvk_cli(ab_b_unknown_key fail "variant B \\(--b\\): .*default.json: \\$\\.render\\.nosuch: unknown key" ab ${CMAKE_SOURCE_DIR}/scenes/default.json
         --b render.nosuch=1)
ptvk_cli(ab_bad_frames fail "--frames needs an integer from 2" ab ${CMAKE_SOURCE_DIR}/scenes/default.json --b render.colouring=average --frames 1)
ptvk_cli(render_default_small ok "wrote .*default_small.png" render ${CMAKE_SOURCE_DIR}/scenes/default.json
         --set image.width=96 --set image.height=96 -o ${CMAKE_CURRENT_BINARY_DIR}/default_small.png --validate)
# RGBA16F is never silently wrong: the default scene (depth complexity ~40)
# is predicted to drift past 1/255 and says to use rgba32f.
ptvk_cli(render_rgba16f_warns ok "warning: RGBA16F accumulation will drift.*use render.framebuffer = .rgba32f."
         render ${CMAKE_SOURCE_DIR}/scenes/default.json --set render.framebuffer=rgba16f --set image.width=64
         --set image.height=64 -o ${CMAKE_CURRENT_BINARY_DIR}/default_rgba16f.exr)
ptvk_cli_data(render_spx spx/spx.inp ok "12936 tets, [0-9]+ visible" render ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/spx_small.json
         --data ${SHARED} -o ${CMAKE_CURRENT_BINARY_DIR}/spx_small.exr --validate)
# The report beside a render holds what the README promises, for each of
# two frames: the device and driver, tets per class (every one of the
# default scene's 82,944 tets counted once), ms per stage, tets/s, device
# bytes per purpose and per tet (tests/cli/check_render_report.py).
add_test(NAME cli_render_report COMMAND bash -c "$<TARGET_FILE:ptvk> render ${CMAKE_SOURCE_DIR}/scenes/default.json --set image.width=32 --set image.height=32 --frames 2 -o ${CMAKE_CURRENT_BINARY_DIR}/r.exr -q --validate && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_render_report.py ${CMAKE_CURRENT_BINARY_DIR}/r.report.json 82944 32 32 2")
set_tests_properties(cli_render_report PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300)

# The exact reference and image metrics. PT against the reference on the
# default scene at 32^2 (pre-integrated colouring, lavapipe) must reach a
# PSNR floor in both spaces (tests/cli/check_diff.py): measured 69.2 dB
# linear and 72.0 dB sRGB, floors 3 dB (rmse x 1.41) below. A psi table
# uploaded transposed (PTINT's flaw) measures 63.4 and 65.8 dB; average
# colouring 71.8 and 75.5. The false-colour image must be written. A
# reference of a different size is refused with that message and exit 1.
set(REF_ENV "${PTVK_TEST_ENV};PTVK_CACHE=${CMAKE_CURRENT_BINARY_DIR}/ref-cache")
add_test(NAME cli_reference_vs_pt COMMAND bash -c
  "rm -f ${CMAKE_CURRENT_BINARY_DIR}/err32.png && $<TARGET_FILE:ptvk> reference ${CMAKE_SOURCE_DIR}/scenes/default.json --set image.width=32 --set image.height=32 -q -o ${CMAKE_CURRENT_BINARY_DIR}/ref32.exr && $<TARGET_FILE:ptvk> render ${CMAKE_SOURCE_DIR}/scenes/default.json --set image.width=32 --set image.height=32 -q --validate -o ${CMAKE_CURRENT_BINARY_DIR}/pt32.exr && $<TARGET_FILE:ptvk> diff ${CMAKE_CURRENT_BINARY_DIR}/pt32.exr ${CMAKE_CURRENT_BINARY_DIR}/ref32.exr --false-colour ${CMAKE_CURRENT_BINARY_DIR}/err32.png > ${CMAKE_CURRENT_BINARY_DIR}/diff32.txt && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_diff.py ${CMAKE_CURRENT_BINARY_DIR}/diff32.txt 66 69 && test -s ${CMAKE_CURRENT_BINARY_DIR}/err32.png")
set_tests_properties(cli_reference_vs_pt PROPERTIES ENVIRONMENT "${REF_ENV}" TIMEOUT 300)
add_test(NAME cli_diff_size_mismatch COMMAND ${EXPECT} fail=1 "^ptvk diff: image sizes differ: 16x16 vs 128x128$" -- bash -c
  "$<TARGET_FILE:ptvk> reference ${CMAKE_SOURCE_DIR}/scenes/default.json --set image.width=16 --set image.height=16 -q -o ${CMAKE_CURRENT_BINARY_DIR}/ref16.exr && $<TARGET_FILE:ptvk> diff ${CMAKE_CURRENT_BINARY_DIR}/ref16.exr ${CMAKE_CURRENT_SOURCE_DIR}/golden/spx_128.exr")
set_tests_properties(cli_diff_size_mismatch PROPERTIES ENVIRONMENT "${REF_ENV}" TIMEOUT 300)
ptvk_cli(diff_missing_file fail "nope.exr: cannot read EXR" diff ${CMAKE_CURRENT_BINARY_DIR}/nope.exr ${CMAKE_CURRENT_SOURCE_DIR}/golden/spx_128.exr)

# Every benchmark scene runs in a short CI variant (32^2, one view, one
# repeat); the test checks the outputs, never the timings.
# The workloads W1 and W2 (README, against PTINT) read the PTINT grid mesh grid48.off,
# generated (never committed) by ../shared/tools/gen_off.py into the build
# folder by a test fixture; without the tool they are skipped.
set(PTVK_BENCH_MESHES ${CMAKE_BINARY_DIR}/bench_meshes)
add_test(NAME bench_mesh_grid48 COMMAND bash -c
  "[ -f \"$0/grid48.off\" ] && exit 0; [ -f \"$1\" ] || { echo \"$1 is missing: the grid48 workloads are skipped\"; exit 0; }; mkdir -p \"$0\" && /usr/bin/python3 \"$1\" 48 \"$0/grid48.off\""
  ${PTVK_BENCH_MESHES} ${CMAKE_SOURCE_DIR}/../shared/tools/gen_off.py)
set_tests_properties(bench_mesh_grid48 PROPERTIES FIXTURES_SETUP grid48 TIMEOUT 300 LABELS "cli;shared-data")
file(GLOB PTVK_BENCH_SCENES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/bench/*.json)
foreach(scene ${PTVK_BENCH_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  set(needs_grid48 "")
  if(name MATCHES "_grid48$")
    set(needs_grid48 "[ -f ${PTVK_BENCH_MESHES}/grid48.off ] || { echo 'grid48.off was not generated (../shared/tools/gen_off.py missing)'; exit 77; }; ")
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/bench_${name})
  set(short --set "bench.size=[[32,32]]" --set bench.views=1 --set bench.repeats=1 --set bench.warmup=0)
  if(NOT name STREQUAL "spx")
    # One configuration for the large meshes; Spx sweeps every axis.
    list(APPEND short --set "bench.colouring=[\"average\"]" --set "bench.sort=[\"bucket:20\"]"
                      --set "bench.framebuffer=[\"rgba32f\"]" --set bench.raster_baseline=false)
  endif()
  # The scene's mesh file, if it has one, is outside data (grid48.off is
  # generated by the fixture above, from the outside ../shared/tools).
  file(READ ${scene} scene_text)
  string(JSON mesh_file ERROR_VARIABLE no_file GET "${scene_text}" mesh file)
  set(need ${PTVK_NEED_DATA})
  if(needs_grid48)
    set(data_label shared-data)
  elseif(no_file)
    set(data_label "")
  else()
    list(APPEND need ${SHARED}/${mesh_file})
    set(data_label shared-data)
  endif()
  add_test(NAME cli_bench_${name}
    COMMAND ${need} -- bash -c "${needs_grid48}\"$<TARGET_FILE:ptvk>\" bench \"$0\" --data ${SHARED} --data ${PTVK_BENCH_MESHES} -o ${out} -q --validate \"$@\" && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_bench.py ${out} && test -s ${out}/error_vs_time.png"
            ${scene} ${short})
  set_tests_properties(cli_bench_${name} PROPERTIES ENVIRONMENT "${REF_ENV}" TIMEOUT 900 SKIP_RETURN_CODE 77
                       LABELS "cli;vulkan;slow;${data_label}")
  if(needs_grid48)
    set_tests_properties(cli_bench_${name} PROPERTIES FIXTURES_REQUIRED grid48)
  endif()
endforeach()

# The numerical-stability suite (engine/stress): every case must be finite, keep
# alpha in [0, 1] and stay within its stated bound of the exact reference.
add_test(NAME stress_suite COMMAND $<TARGET_FILE:ptvk> stress --validate -o ${CMAKE_CURRENT_BINARY_DIR}/stress.json)
set_tests_properties(stress_suite PROPERTIES LABELS "stress;cli;vulkan;slow" ENVIRONMENT "${REF_ENV}" TIMEOUT 600)
# The same suite through the indexed draw, the paper's fan triangles (the
# default is the silhouette draw, whose fragments interpolate the fan
# themselves).
add_test(NAME stress_suite_indexed COMMAND $<TARGET_FILE:ptvk> stress --draw indexed --validate
         -o ${CMAKE_CURRENT_BINARY_DIR}/stress_indexed.json)
set_tests_properties(stress_suite_indexed PROPERTIES LABELS "stress;cli;vulkan;slow" ENVIRONMENT "${REF_ENV}" TIMEOUT 600)
ptvk_cli(stress_bad_draw fail "--draw: must be one of silhouette, indexed, pull, got 'fans'" stress --draw fans)
ptvk_cli(stress_no_match fail "no stress case matches" stress --filter no-such-case)

# glTF context (scene key `context`): an animation of 3 keyframes gives 3 frames with
# the keyframe cameras, or 5 interpolated ones with --frames 5; bad files
# and bad keys are clear errors.
set(CTX ${CMAKE_SOURCE_DIR}/tests/data/scenes)
add_test(NAME cli_context_animation_frames COMMAND bash -c
  "$<TARGET_FILE:ptvk> render ${CTX}/context_anim.json -q --validate -o ${CMAKE_CURRENT_BINARY_DIR}/anim.exr && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_camera_path.py ${CMAKE_CURRENT_BINARY_DIR}/anim.report.json 0,0,4 1,0.5,4 1,0.5,2.5 && $<TARGET_FILE:ptvk> render ${CTX}/context_anim.json -q --validate --frames 5 -o ${CMAKE_CURRENT_BINARY_DIR}/anim5.exr && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_camera_path.py ${CMAKE_CURRENT_BINARY_DIR}/anim5.report.json 0,0,4 0.75,0.375,4 1,0.5,3.625 1,0.5,3.0625 1,0.5,2.5")
set_tests_properties(cli_context_animation_frames PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300)
# The quad behind 0.2 of the slab and the open slab show the colours the
# scene and its glTF imply, on the sides they imply
# (tests/cli/check_context_quad.py derives them).
add_test(NAME cli_context_quad_render COMMAND bash -c
  "rm -f ${CMAKE_CURRENT_BINARY_DIR}/quad.png && $<TARGET_FILE:ptvk> render ${CTX}/context_quad.json -q --validate -o ${CMAKE_CURRENT_BINARY_DIR}/quad.png && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_context_quad.py ${CMAKE_CURRENT_BINARY_DIR}/quad.png ${CTX}/context_quad.json")
set_tests_properties(cli_context_quad_render PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300)
add_test(NAME cli_context_bench COMMAND bash -c
  "$<TARGET_FILE:ptvk> bench ${CTX}/context_quad.json -q --validate -o ${CMAKE_CURRENT_BINARY_DIR}/bench_context && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_bench.py ${CMAKE_CURRENT_BINARY_DIR}/bench_context")
set_tests_properties(cli_context_bench PROPERTIES ENVIRONMENT "${REF_ENV}" TIMEOUT 300)
ptvk_cli(context_bad_gltf fail "lines.gltf.*meshes\\[0\\]\\.primitives\\[0\\]" render ${CTX}/context_lines.json -o ${CMAKE_CURRENT_BINARY_DIR}/lines.exr)
ptvk_cli(context_unknown_key fail "context_quad.json: [$].context.cam: unknown key" render ${CTX}/context_quad.json --set context.cam=1)
ptvk_cli(context_unknown_camera fail "no camera named 'Side'.*'Top'" render ${CTX}/context_quad.json --set context.camera=Side)

# Labels of the tests above that are not plain ptvk_cli ones, and the
# ptvk_cli ones that open a Vulkan device (render, reference against PT,
# bench, context renders): the sync-validation run selects `-L vulkan`.
ptvk_label(cli cli_render_report cli_reference_vs_pt cli_diff_size_mismatch cli_context_animation_frames
           cli_context_quad_render cli_context_bench)
ptvk_label(vulkan cli_render_report cli_reference_vs_pt cli_context_animation_frames cli_context_quad_render
           cli_context_bench)
