find_package(GTest REQUIRED)
include(GoogleTest)

# The real data sets outside the repository. A test that needs one skips
# (GTEST_SKIP in tests/unit/SharedDataSupport.hpp; exit 77 from
# tests/cli/need_data.sh) when it is missing; $PTVK_DATA overrides the
# root at run time for the unit tests.
if(DEFINED ENV{PTVK_DATA})
  set(PTVK_SHARED_DATA_DEFAULT "$ENV{PTVK_DATA}")
else()
  set(PTVK_SHARED_DATA_DEFAULT "${CMAKE_SOURCE_DIR}/../shared/data")
endif()
set(PTVK_SHARED_DATA_DIR "${PTVK_SHARED_DATA_DEFAULT}" CACHE PATH "Root of the outside data sets the tests use")

# Unit tests: one executable, one source file per component.
add_executable(ptvk_unit ${PTVK_UNIT_SOURCES})
target_compile_options(ptvk_unit PRIVATE ${PTVK_WARNINGS})
target_link_libraries(ptvk_unit PRIVATE ptvk_app PkgConfig::NETCDF GTest::gtest GTest::gtest_main)
target_compile_definitions(ptvk_unit PRIVATE
  PTVK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PTVK_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PTVK_SHARED_DATA="${PTVK_SHARED_DATA_DIR}"
  PTVK_BINARY_DIR="${CMAKE_BINARY_DIR}")
# The validation layer is on in every test (see tests/unit/VkTestSupport.hpp);
# a lavapipe-only ICD keeps CI deterministic.
set(PTVK_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "PTVK_VALIDATION=1"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg)

# Labels (ctest -L): cpu, vulkan (needs a device; the sync-validation run
# selects these), cli, window (Xvfb), shared-data (skips without the outside
# data), slow. The unit tests are discovered in four groups by gtest filter:
# Vulkan fixtures, and the tests that start with PTVK_NEED_SHARED_DATA.
set(PTVK_VULKAN_SUITES "VkTest.*:*/GoldenTest.*:*/SlabTest.*:*/SingleTetTest.*")
set(PTVK_DATA_CPU_TESTS "LoaderUcd.Spx*:LoaderOff.MatchesSpx*:RawVolumeLoader.Neghip*:AvsFieldLoader.Lobster*:AvsFieldLoader.TruncatedData:Plot3dLoader.BluntFin*:Plot3dLoader.Combustor*:Plot3dLoader.PostIblank*")
set(PTVK_DATA_VULKAN_TESTS "VkTest.*OnSpx:*/GoldenTest.*/spx*")
# List-valued properties (LABELS, ENVIRONMENT) do not survive
# gtest_discover_tests' PROPERTIES in CMake 3.25 (only their first item
# arrived: the unit tests ran without PTVK_VALIDATION=1), so ctest sets them
# from ptvk_unit_properties.cmake after the discovered tests are defined.
set(group_index 0)
set(unit_properties "")
foreach(group "vulkan;shared-data;${PTVK_DATA_VULKAN_TESTS}"
              "vulkan;${PTVK_VULKAN_SUITES}-${PTVK_DATA_VULKAN_TESTS}"
              "cpu;shared-data;${PTVK_DATA_CPU_TESTS}"
              "cpu;-${PTVK_VULKAN_SUITES}:${PTVK_DATA_CPU_TESTS}")
  list(POP_BACK group filter)
  math(EXPR group_index "${group_index} + 1")
  gtest_discover_tests(ptvk_unit TEST_FILTER "${filter}" TEST_LIST ptvk_unit_group${group_index} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
  string(APPEND unit_properties
    "if(ptvk_unit_group${group_index})\n"
    "  set_tests_properties(\${ptvk_unit_group${group_index}} PROPERTIES LABELS \"${group}\" ENVIRONMENT \"${PTVK_TEST_ENV}\")\n"
    "endif()\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ptvk_unit_properties.cmake "${unit_properties}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/ptvk_unit_properties.cmake)

# CLI tests need_data.sh DATA_FILE -- command: skip (77) if the data is missing.
set(PTVK_NEED_DATA ${CMAKE_CURRENT_SOURCE_DIR}/cli/need_data.sh)
# ptvk_label(LABEL tests...): adds a label to CLI tests.
function(ptvk_label label)
  set_property(TEST ${ARGN} APPEND PROPERTY LABELS ${label})
endfunction()

# CLI tests: run the real binary on scenes and files.
foreach(t ${PTVK_CLI_TEST_FILES})
  include(${t})
endforeach()

# Every test carries a label by kind (the labels above): the sync-validation
# run (-L vulkan) and any selection by kind depend on it. The discovered unit
# tests get theirs from ptvk_unit_properties.cmake.
get_property(ptvk_all_tests DIRECTORY PROPERTY TESTS)
foreach(t ${ptvk_all_tests})
  get_test_property(${t} LABELS labels)
  if(NOT labels MATCHES "(^|;)(cpu|vulkan|cli|window)(;|$)")
    message(FATAL_ERROR "test ${t} has no label by kind (cpu, vulkan, cli or window): it has '${labels}'")
  endif()
endforeach()

# Benchmarks print figures and are never run as tests (timings are not
# asserted); they are built so they cannot rot.
foreach(bench sorter reference)
  add_executable(ptvk_bench_${bench} ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_${bench}.cpp)
  target_compile_options(ptvk_bench_${bench} PRIVATE ${PTVK_WARNINGS})
  target_compile_definitions(ptvk_bench_${bench} PRIVATE PTVK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(ptvk_bench_${bench} PRIVATE ptvk_engine)
endforeach()
