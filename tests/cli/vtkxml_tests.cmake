# The VTK XML family through the ptvk binary: info and render on files
# VTK wrote (tests/data/vtkxml), block and time-step selection, and the
# errors a user sees.
set(VTKXML ${CMAKE_CURRENT_SOURCE_DIR}/data/vtkxml)
set(VTKXML_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes)
ptvk_cli(info_vts ok "tets: +60$" info ${VTKXML}/vts_binary_zlib.vts)
ptvk_cli(info_pvtu_pieces ok "pieces: +2" info ${VTKXML}/pvtu/tets.pvtu)
ptvk_cli(info_vtm_blocks ok "blocks: +2 read, 2 skipped .no volume." info ${VTKXML}/blocks.vtm)
ptvk_cli(info_vtm_skipped ok "  skipped dataset 1 'skin' .*polygonal data" info ${VTKXML}/blocks.vtm)
ptvk_cli(info_vtm_selected ok "tets: +60$" info ${VTKXML_SCENES}/vtkxml_blocks.json --set "mesh.blocks=[\"solid\"]")
ptvk_cli(info_vtm_bad_block fail "blocks.vtm: no block named 'nope'" info ${VTKXML_SCENES}/vtkxml_blocks.json --set "mesh.blocks=[\"nope\"]")
ptvk_cli(info_pvd_time ok "time step: +1 of 3 .time 0.5." info ${VTKXML_SCENES}/vtkxml_series.json --set mesh.time=0.5)
ptvk_cli(info_pvd_bad_step fail "series.pvd: time step 7 does not exist: there are 3" info ${VTKXML_SCENES}/vtkxml_series.json --set mesh.time_step=7)
ptvk_cli(info_flat_vts fail "flat.vts: the StructuredGrid is not 3D" info ${VTKXML}/flat.vts)
ptvk_cli(render_vts ok "60 tets, [1-9][0-9]* visible" render ${VTKXML_SCENES}/vtkxml_vts.json
         -o ${CMAKE_CURRENT_BINARY_DIR}/vtkxml_vts.png --validate)
ptvk_cli(render_vtm ok "120 tets, [1-9][0-9]* visible" render ${VTKXML_SCENES}/vtkxml_blocks.json
         -o ${CMAKE_CURRENT_BINARY_DIR}/vtkxml_vtm.png --validate)
# A .pvd without an orbit: --frames steps through the time steps, one
# image per frame, and the report says which step each frame shows.
add_test(NAME cli_render_pvd_frames COMMAND ${EXPECT} ok "\"time_step\": 2" -- bash -c
  "rm -f ${CMAKE_CURRENT_BINARY_DIR}/pvd_*.png && $<TARGET_FILE:ptvk> render ${VTKXML_SCENES}/vtkxml_series.json --frames 3 -q --validate -o ${CMAKE_CURRENT_BINARY_DIR}/pvd.png && test -s ${CMAKE_CURRENT_BINARY_DIR}/pvd_0000.png && test -s ${CMAKE_CURRENT_BINARY_DIR}/pvd_0002.png && cat ${CMAKE_CURRENT_BINARY_DIR}/pvd.report.json")
set_tests_properties(cli_render_pvd_frames PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 300 LABELS "cli;vulkan")
