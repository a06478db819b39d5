# Tests of `ptvk explore`. The windowed ones run under a private
# Xvfb (with_xvfb.sh) on lavapipe with the validation layer on; the scripted
# mode (--frames N) drives the explorer and explore_check.sh compares its
# screenshot and its presented window with `ptvk render` of the camera it
# printed, and checks the bucket-while-moving / exact-when-still policy.
set(XVFB ${CMAKE_CURRENT_SOURCE_DIR}/cli/with_xvfb.sh)
# Own names for what cli_tests.cmake also defines: include order must not matter.
set(EXPLORE_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(EXPLORE_DATA ${PTVK_SHARED_DATA_DIR})
set(EXPLORE_BAD ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes)
set(EXPLORE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/cli/explore_check.sh)
set(EXPLORE_OUT ${CMAKE_CURRENT_BINARY_DIR}/explore)
set(EXPLORE_SCENE ${CMAKE_SOURCE_DIR}/scenes/default.json --set "mesh.generator.cells=[8,8,8]"
    --set image.width=96 --set image.height=96)

# ptvk_explore_check(name [DATA file] args...): DATA names an outside data
# file (under EXPLORE_DATA) the test needs.
function(ptvk_explore_check name)
  set(need ${PTVK_NEED_DATA})
  set(labels cli vulkan window)
  if(ARGV1 STREQUAL "DATA")
    list(APPEND need ${EXPLORE_DATA}/${ARGV2})
    list(APPEND labels shared-data)
    list(REMOVE_AT ARGN 0 1)
  endif()
  add_test(NAME explore_${name} COMMAND ${need} -- ${XVFB} ${EXPLORE_CHECK} $<TARGET_FILE:ptvk> ${EXPLORE_OUT}/${name} ${ARGN})
  # 77: no Xvfb could be started (with_xvfb.sh), or the data is missing.
  set_tests_properties(explore_${name} PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77
                       LABELS "${labels}")
endfunction()

# Orbit for 9 frames (bucket sort), hold still for 3 (exact): the screenshot
# equals ptvk render of the printed camera, and so does the window.
ptvk_explore_check(orbit_matches_render ${EXPLORE_SCENE} -- --frames 12 --orbit)
# Keys: average colouring and opacity x1.25 (a TF re-upload), pressed while
# orbiting; the render with the same settings must match.
ptvk_explore_check(keys_colouring_opacity ${EXPLORE_SCENE} -- --frames 10 --orbit --keys "c+")
# The sorter key leaves the adaptive policy for a fixed bucket sort.
ptvk_explore_check(key_sorter ${EXPLORE_SCENE} -- --frames 6 --orbit --keys s)
# A resize mid-run recreates the swapchain and rerenders at the new size.
ptvk_explore_check(resize ${EXPLORE_SCENE} -- --frames 10 --orbit --resize 120x72)
# An orthographic scene camera, on a real mesh.
ptvk_explore_check(spx_ortho DATA spx/spx.inp ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/spx_small.json --data ${EXPLORE_DATA}
                   --set camera.projection=orthographic --set image.width=80 --set image.height=64 -- --frames 8 --orbit)

# The sorter key must actually have switched: every frame after it says bucket.
add_test(NAME explore_key_sorter_switches COMMAND ${XVFB} ${EXPLORE_EXPECT} ok "frame 5 moving=0 sorter=bucket:20 policy=bucket:20"
         -- $<TARGET_FILE:ptvk> explore ${EXPLORE_SCENE} --frames 6 --keys s --validate)
# The resize must have reached the renderer.
add_test(NAME explore_resize_size COMMAND ${XVFB} ${EXPLORE_EXPECT} ok "frame 9 .* size=120x72 "
         -- $<TARGET_FILE:ptvk> explore ${EXPLORE_SCENE} --frames 10 --resize 120x72 --validate)
set_tests_properties(explore_key_sorter_switches explore_resize_size PROPERTIES
                     ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "cli;vulkan;window")

# Errors: a message and a clean non-zero exit, never a crash.
add_test(NAME explore_no_display COMMAND ${EXPLORE_EXPECT} fail "ptvk explore: cannot open a window \\(is DISPLAY set\\?\\)"
         -- env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:ptvk> explore ${EXPLORE_SCENE} --frames 2)
add_test(NAME explore_missing_scene COMMAND ${EXPLORE_EXPECT} fail "ptvk explore: .*nope.json"
         -- $<TARGET_FILE:ptvk> explore ${CMAKE_CURRENT_BINARY_DIR}/nope.json --frames 2)
add_test(NAME explore_bad_scene COMMAND ${EXPLORE_EXPECT} fail "bad_json.json:4: invalid JSON"
         -- $<TARGET_FILE:ptvk> explore ${EXPLORE_BAD}/bad_json.json --frames 2)
add_test(NAME explore_missing_mesh COMMAND ${EXPLORE_EXPECT} fail "cannot find 'no/such/mesh.inp'"
         -- $<TARGET_FILE:ptvk> explore ${EXPLORE_BAD}/missing_mesh.json --frames 2)
add_test(NAME explore_bad_frames COMMAND ${EXPLORE_EXPECT} fail "--frames needs an integer"
         -- $<TARGET_FILE:ptvk> explore ${EXPLORE_SCENE} --frames 0)
add_test(NAME explore_orbit_needs_frames COMMAND ${EXPLORE_EXPECT} fail "need --frames N"
         -- $<TARGET_FILE:ptvk> explore ${EXPLORE_SCENE} --orbit)
add_test(NAME explore_help_lists_keys COMMAND ${EXPLORE_EXPECT} ok "c +switch colouring: average / partial pre-integration"
         -- $<TARGET_FILE:ptvk> explore --help)
add_test(NAME explore_main_help_lists_keys COMMAND ${EXPLORE_EXPECT} ok "explorer keys"
         -- $<TARGET_FILE:ptvk> --help)
set_tests_properties(explore_no_display explore_missing_scene explore_bad_scene explore_missing_mesh
                     explore_bad_frames explore_orbit_needs_frames explore_help_lists_keys
                     explore_main_help_lists_keys PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 120
                     LABELS "cli;vulkan")

# What the X server shows in the window is exactly ptvk render's PNG (needs
# ImageMagick to grab and compare; skipped without it).
add_test(NAME explore_window_shows_render COMMAND ${XVFB} ${CMAKE_CURRENT_SOURCE_DIR}/cli/explore_window_capture.sh
         $<TARGET_FILE:ptvk> ${EXPLORE_OUT}/window_capture ${EXPLORE_SCENE} --set image.width=144 --set image.height=100)
set_tests_properties(explore_window_shows_render PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77
                     LABELS "cli;vulkan;window")
