# The Python extension ptvk._core (nanobind), built by scikit-build-core
# from the root pyproject.toml (`pip install .`), linking the same engine
# libraries as the ptvk binary.
find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)

file(GLOB PTVK_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(_core NB_STATIC ${PTVK_PY_SOURCES})
# nanobind's headers as system headers: the project's warnings (and
# -Werror in CI) apply to our sources, not to theirs.
set_target_properties(nanobind-static PROPERTIES SYSTEM ON)
target_compile_options(_core PRIVATE ${PTVK_WARNINGS})
target_link_libraries(_core PRIVATE ptvk_engine)
install(TARGETS _core LIBRARY DESTINATION ptvk)
