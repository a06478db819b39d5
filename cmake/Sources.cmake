# Every source file of the build, by library. Listed by hand (no globs),
# so a file is built because it is named here; the check at the end of
# CMakeLists.txt stops the configure step, naming the file, when a source
# under engine/, shaders/ or tests/ is in no list.

# ptvk_base: no Vulkan (core, mesh, scene, pt)
set(PTVK_BASE_SOURCES
    engine/core/FileBytes.cpp
    engine/core/Result.cpp
    engine/core/TextReader.cpp
    engine/core/Tokenizer.cpp
    engine/mesh/AvsFieldLoader.cpp
    engine/mesh/Base64.cpp
    engine/mesh/CellMesh.cpp
    engine/mesh/CellSplit.cpp
    engine/mesh/DerivedPoints.cpp
    engine/mesh/ExodusLoader.cpp
    engine/mesh/Generators.cpp
    engine/mesh/GmshLoader.cpp
    engine/mesh/HigherOrder.cpp
    engine/mesh/LoaderSupport.cpp
    engine/mesh/MeshLoader.cpp
    engine/mesh/NcClassicHeader.cpp
    engine/mesh/NcFile.cpp
    engine/mesh/OffLoader.cpp
    engine/mesh/Plot3dLoader.cpp
    engine/mesh/PolyhedronSplit.cpp
    engine/mesh/PvdLoader.cpp
    engine/mesh/RawVolumeLoader.cpp
    engine/mesh/StructuredSplit.cpp
    engine/mesh/TetMesh.cpp
    engine/mesh/UcdLoader.cpp
    engine/mesh/ValueType.cpp
    engine/mesh/VtiLoader.cpp
    engine/mesh/VtkCells.cpp
    engine/mesh/VtkCellsToTets.cpp
    engine/mesh/VtkLegacyAttributes.cpp
    engine/mesh/VtkLegacyDatasets.cpp
    engine/mesh/VtkLegacyLoader.cpp
    engine/mesh/VtkLegacyScanner.cpp
    engine/mesh/VtkLegacyValues.cpp
    engine/mesh/VtkXmlCollection.cpp
    engine/mesh/VtkXmlFields.cpp
    engine/mesh/VtkXmlFile.cpp
    engine/mesh/VtkXmlParallelLoader.cpp
    engine/mesh/VtkXmlPayload.cpp
    engine/mesh/VtkXmlStructured.cpp
    engine/mesh/VtmLoader.cpp
    engine/mesh/VtrLoader.cpp
    engine/mesh/VtsLoader.cpp
    engine/mesh/VtuLoader.cpp
    engine/mesh/XmlTokenizer.cpp
    engine/scene/Camera.cpp
    engine/scene/GltfAccessors.cpp
    engine/scene/GltfAnimation.cpp
    engine/scene/GltfBuffers.cpp
    engine/scene/GltfCameras.cpp
    engine/scene/GltfGlb.cpp
    engine/scene/GltfMeshes.cpp
    engine/scene/GltfNodes.cpp
    engine/scene/GltfPrecheck.cpp
    engine/scene/GltfSampler.cpp
    engine/scene/GltfScene.cpp
    engine/scene/GltfTinyGltf.cpp
    engine/scene/SceneContext.cpp
    engine/scene/SceneLoader.cpp
    engine/scene/SceneNames.cpp
    engine/scene/SegmentDepthBounds.cpp
    engine/scene/TfTexels.cpp
    engine/scene/TransferFunction.cpp
    engine/pt/CaseTable.cpp
    engine/pt/CpuClassifier.cpp
    engine/pt/FanIndexStream.cpp
    engine/pt/OpticalModel.cpp
    engine/pt/PsiTable.cpp
    engine/pt/ScreenRegions.cpp
    engine/pt/Sorter.cpp)

# GLSL stages compiled to SPIR-V (the .glsl and .h files they include are tracked by depfiles)
set(PTVK_SHADER_SOURCES
    shaders/baseline.frag
    shaders/baseline.vert
    shaders/classify.frag
    shaders/classify.vert
    shaders/classify_case.frag
    shaders/classify_thick.frag
    shaders/draw_records.frag
    shaders/fan.vert
    shaders/fan_average.frag
    shaders/fan_average_context.frag
    shaders/fan_average_context_silhouette.frag
    shaders/fan_average_silhouette.frag
    shaders/fan_capture.vert
    shaders/fan_indexed.vert
    shaders/fan_indexed_capture.vert
    shaders/fan_preint.frag
    shaders/fan_preint_context.frag
    shaders/fan_preint_context_silhouette.frag
    shaders/fan_preint_silhouette.frag
    shaders/fan_silhouette.vert
    shaders/fan_silhouette_capture.vert
    shaders/opaque.frag
    shaders/opaque.vert
    shaders/radix_commands.comp
    shaders/radix_histogram.comp
    shaders/radix_prep.comp
    shaders/radix_scan.comp
    shaders/radix_scatter.comp)

# ptvk_engine: Vulkan, images, reference, metrics, render, stress, run
set(PTVK_GPU_SOURCES
    engine/vk/Buffer.cpp
    engine/vk/Check.cpp
    engine/vk/Commands.cpp
    engine/vk/Descriptors.cpp
    engine/vk/Device.cpp
    engine/vk/HostHeap.cpp
    engine/vk/Image.cpp
    engine/vk/MemoryTracker.cpp
    engine/vk/Pipeline.cpp
    engine/vk/Queries.cpp
    engine/vk/Swapchain.cpp
    engine/vk/Sync.cpp
    engine/vk/Upload.cpp
    engine/image/ImageIo.cpp
    engine/reference/ReferenceRenderer.cpp
    engine/reference/TetBvh.cpp
    engine/metrics/ImageMetrics.cpp
    engine/render/ClassifyPass.cpp
    engine/render/ColorTarget.cpp
    engine/render/DrawRecordPass.cpp
    engine/render/FanPass.cpp
    engine/render/GridDraw.cpp
    engine/render/GpuRadixSorter.cpp
    engine/render/HalfFloatDrift.cpp
    engine/render/OpaquePass.cpp
    engine/render/PtRenderer.cpp
    engine/render/RenderResource.cpp
    engine/render/Report.cpp
    engine/render/SceneInputs.cpp
    engine/render/SortStage.cpp
    engine/stress/CaseMeshes.cpp
    engine/stress/CaseScenes.cpp
    engine/stress/CasesCamera.cpp
    engine/stress/CasesExtinction.cpp
    engine/stress/CasesField.cpp
    engine/stress/CasesGeometry.cpp
    engine/stress/ErrorModel.cpp
    engine/stress/Mutants.cpp
    engine/stress/StressCases.cpp
    engine/stress/StressRunner.cpp
    engine/run/ReferenceCache.cpp
    engine/run/RenderSetup.cpp)

# ptvk_app: the commands (engine/app without main.cpp)
set(PTVK_APP_SOURCES
    engine/app/AbCommand.cpp
    engine/app/BenchCommand.cpp
    engine/app/Cli.cpp
    engine/app/ExploreCommand.cpp
    engine/app/Explorer.cpp
    engine/app/ExplorerCamera.cpp
    engine/app/ExplorerInput.cpp
    engine/app/ExplorerPresenter.cpp
    engine/app/ExplorerPresets.cpp
    engine/app/InfoCommand.cpp
    engine/app/ReferenceCommand.cpp
    engine/app/RenderCommand.cpp
    engine/app/StressCommand.cpp)

# ptvk_unit: one test file per component
set(PTVK_UNIT_SOURCES
    tests/unit/test_base64.cpp
    tests/unit/test_buffer_view.cpp
    tests/unit/test_case_table.cpp
    tests/unit/test_cell_mesh.cpp
    tests/unit/test_cell_split.cpp
    tests/unit/test_context.cpp
    tests/unit/test_cpu_classifier.cpp
    tests/unit/test_explorer_camera.cpp
    tests/unit/test_fan_index_stream.cpp
    tests/unit/test_fan_paths.cpp
    tests/unit/test_frame_heap.cpp
    tests/unit/test_screen_regions.cpp
    tests/unit/test_gltf_scene.cpp
    tests/unit/test_golden.cpp
    tests/unit/test_gpu_radix.cpp
    tests/unit/test_higher_order.cpp
    tests/unit/test_loader_exodus.cpp
    tests/unit/test_loader_gmsh.cpp
    tests/unit/test_loader_off.cpp
    tests/unit/test_loader_plot3d.cpp
    tests/unit/test_loader_ucd.cpp
    tests/unit/test_loader_volume.cpp
    tests/unit/test_loader_vtk.cpp
    tests/unit/test_loader_vtk_grids_cells.cpp
    tests/unit/test_loader_vtkxml_collections.cpp
    tests/unit/test_loader_vtkxml_structured.cpp
    tests/unit/test_loader_vtu.cpp
    tests/unit/test_loader_vtu_polyhedra.cpp
    tests/unit/test_mapped_readback.cpp
    tests/unit/test_metrics.cpp
    tests/unit/test_optical_model.cpp
    tests/unit/test_psi_table.cpp
    tests/unit/test_pt_render.cpp
    tests/unit/test_pt_vs_reference.cpp
    tests/unit/test_reference.cpp
    tests/unit/test_render_resource.cpp
    tests/unit/test_render_setup.cpp
    tests/unit/test_scene.cpp
    tests/unit/test_scene_names.cpp
    tests/unit/test_sorter.cpp
    tests/unit/test_segment_depth_bounds.cpp
    tests/unit/test_tf_texels.cpp
    tests/unit/test_tokenizer.cpp
    tests/unit/test_transparent_cull.cpp
    tests/unit/test_xml_tokenizer.cpp)

# libFuzzer targets over the loaders (PTVK_FUZZ)
set(PTVK_FUZZ_SOURCES
    tests/fuzz/fuzz_avs_field.cpp
    tests/fuzz/fuzz_exodus.cpp
    tests/fuzz/fuzz_gltf.cpp
    tests/fuzz/fuzz_gmsh.cpp
    tests/fuzz/fuzz_off.cpp
    tests/fuzz/fuzz_plot3d.cpp
    tests/fuzz/fuzz_raw_volume.cpp
    tests/fuzz/fuzz_ucd.cpp
    tests/fuzz/fuzz_vtk.cpp
    tests/fuzz/fuzz_vtkxml_collection.cpp
    tests/fuzz/fuzz_vtkxml_structured.cpp
    tests/fuzz/fuzz_vtu.cpp)

# CLI tests, one file per area
set(PTVK_CLI_TEST_FILES
    tests/cli/cli_tests.cmake
    tests/cli/explore_tests.cmake
    tests/cli/vtk_cells_tests.cmake
    tests/cli/vtkxml_tests.cmake)

# Absolute paths for add_library, add_custom_command and include().
foreach(list PTVK_BASE_SOURCES PTVK_SHADER_SOURCES PTVK_GPU_SOURCES PTVK_APP_SOURCES PTVK_UNIT_SOURCES
             PTVK_FUZZ_SOURCES PTVK_CLI_TEST_FILES)
  list(TRANSFORM ${list} PREPEND "${CMAKE_SOURCE_DIR}/")
endforeach()

# ptvk_check_sources_listed(): stops the configure step when a source file
# exists that no list above names (it would silently not be built, or a
# test file not run). The glob only checks; it never decides what is built.
function(ptvk_check_sources_listed)
  file(GLOB_RECURSE found RELATIVE ${CMAKE_SOURCE_DIR}
       ${CMAKE_SOURCE_DIR}/engine/*.cpp ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag
       ${CMAKE_SOURCE_DIR}/shaders/*.comp ${CMAKE_SOURCE_DIR}/shaders/*.geom ${CMAKE_SOURCE_DIR}/tests/unit/*.cpp
       ${CMAKE_SOURCE_DIR}/tests/fuzz/*.cpp ${CMAKE_SOURCE_DIR}/tests/cli/*.cmake
       ${CMAKE_SOURCE_DIR}/python/src/*.cpp)
  set(listed ${PTVK_BASE_SOURCES} ${PTVK_SHADER_SOURCES} ${PTVK_GPU_SOURCES} ${PTVK_APP_SOURCES}
             ${PTVK_UNIT_SOURCES} ${PTVK_FUZZ_SOURCES} ${PTVK_CLI_TEST_FILES} ${CMAKE_SOURCE_DIR}/engine/app/main.cpp)
  # The Python module lists its own sources (python/CMakeLists.txt).
  file(STRINGS ${CMAKE_SOURCE_DIR}/python/CMakeLists.txt py_lines REGEX "src/")
  string(REGEX MATCHALL "src/[A-Za-z0-9_]+\.cpp" py_sources "${py_lines}")
  list(TRANSFORM py_sources PREPEND "${CMAKE_SOURCE_DIR}/python/")
  list(APPEND listed ${py_sources})
  foreach(f ${found})
    if(NOT "${CMAKE_SOURCE_DIR}/${f}" IN_LIST listed)
      message(FATAL_ERROR "${f} is in no source list: add it to cmake/Sources.cmake (python/src: python/CMakeLists.txt)")
    endif()
  endforeach()
endfunction()
