# The Python extension ptvk._core (nanobind), built by scikit-build-core
# from the root pyproject.toml (`pip install .`), linking the same engine
# libraries as the ptvk binary.
find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_core NB_STATIC
  src/Arrays.cpp src/Errors.cpp src/ImageBindings.cpp src/MeshBindings.cpp src/Module.cpp src/RendererBindings.cpp)
# nanobind's headers as system headers: the project's warnings (and
# -Werror in CI) apply to our sources, not to theirs.
set_target_properties(nanobind-static PROPERTIES SYSTEM ON)
target_compile_options(_core PRIVATE ${PTVK_WARNINGS})
target_link_libraries(_core PRIVATE ptvk_engine)
install(TARGETS _core LIBRARY DESTINATION ptvk)
