find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one executable, one source file per component.
file(GLOB PTVK_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(ptvk_unit ${PTVK_UNIT_SOURCES})
target_compile_options(ptvk_unit PRIVATE ${PTVK_WARNINGS})
target_link_libraries(ptvk_unit PRIVATE ptvk_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(ptvk_unit PRIVATE
  PTVK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PTVK_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PTVK_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  PTVK_BINARY_DIR="${CMAKE_BINARY_DIR}")
# The validation layer is on in every test (see tests/unit/VkTestSupport.hpp);
# a lavapipe-only ICD keeps CI deterministic.
set(PTVK_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "PTVK_VALIDATION=1"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg)
gtest_discover_tests(ptvk_unit
  PROPERTIES ENVIRONMENT "${PTVK_TEST_ENV}" TIMEOUT 600
  DISCOVERY_TIMEOUT 60)

# CLI tests: run the real binary on scenes and files.
file(GLOB PTVK_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
foreach(t ${PTVK_CLI_TESTS})
  include(${t})
endforeach()

# Benchmarks print figures and are never run as tests (timings are not
# asserted); they are built so they cannot rot.
add_executable(ptvk_bench_sorter ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_sorter.cpp)
target_compile_options(ptvk_bench_sorter PRIVATE ${PTVK_WARNINGS})
target_link_libraries(ptvk_bench_sorter PRIVATE ptvk_engine)
