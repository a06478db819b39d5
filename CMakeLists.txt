cmake_minimum_required(VERSION 3.25)
project(ptvk VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PTVK_WERROR "Treat warnings as errors" OFF)
option(PTVK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PTVK_FUZZ "Build only the loaders and their libFuzzer targets (clang)" OFF)
option(PTVK_TESTS "Build the test suite" ON)
option(PTVK_PYTHON "Build the Python module ptvk._core (python/)" OFF)
# scikit-build-core (`pip install .`, pyproject.toml) configures the same
# tree with the module on and builds only the module's target, so the
# build folder scripts/setup.sh made is reused as it is.
if(SKBUILD)
  set(PTVK_PYTHON ON)
endif()
if(PTVK_PYTHON)
  # The static engine libraries go into a shared extension module, so the
  # whole tree (the ptvk binary too, which is PIE anyway) is PIC.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  find_program(PTVK_CCACHE ccache)
  if(PTVK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${PTVK_CCACHE})
  endif()
endif()

# -Wno-restrict: GCC 12 false positives inside std::string (GCC bug 105329).
# -Wno-missing-field-initializers: the Vulkan idiom `VkFoo x{VK_STRUCTURE_TYPE_FOO}`
# value-initialises every other member on purpose.
set(PTVK_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND PTVK_WARNINGS -Wno-restrict)
endif()
if(PTVK_WERROR)
  list(APPEND PTVK_WARNINGS -Werror)
endif()
if(PTVK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
# Exodus II files are netCDF (engine/mesh/NcFile.cpp): Debian's libnetcdf-dev.
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)

# ---------------------------------------------------------------- base library
# Core utilities, meshes, scenes and the CPU side of PT: no Vulkan, so the
# fuzz targets and most unit tests build quickly.
include(${CMAKE_SOURCE_DIR}/cmake/Sources.cmake)
ptvk_check_sources_listed()
add_library(ptvk_base STATIC ${PTVK_BASE_SOURCES})
target_include_directories(ptvk_base PUBLIC ${CMAKE_SOURCE_DIR}/engine ${CMAKE_SOURCE_DIR}/shaders)
target_compile_options(ptvk_base PRIVATE ${PTVK_WARNINGS})
target_link_libraries(ptvk_base PUBLIC glm::glm nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
# glTF context geometry and cameras (engine/scene/GltfScene.cpp): Debian's
# prebuilt tinygltf, used only when a scene names a glTF file.
find_package(TinyGLTF REQUIRED)
target_link_libraries(ptvk_base PRIVATE TinyGLTF::TinyGLTF PkgConfig::NETCDF)
target_compile_definitions(ptvk_base PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

if(PTVK_FUZZ)
  # libFuzzer + ASan + UBSan over the loaders only (clang).
  target_compile_options(ptvk_base PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  foreach(src ${PTVK_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ptvk_base)
  endforeach()
  return()
endif()

find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(OpenEXR REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# ---------------------------------------------------------------- shaders
# GLSL is compiled at build time to SPIR-V 1.5 (vulkan1.2 target: avoids the
# LocalSizeId that SPIR-V 1.6 emits) and embedded as uint32 arrays. A shader
# that fails to compile fails the build with glslang's file:line message.
set(PTVK_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders)
file(MAKE_DIRECTORY ${PTVK_SHADER_DIR})
set(PTVK_SHADER_HEADERS "")
set(PTVK_SHADER_TABLE "")
set(PTVK_SHADER_INCLUDES "")
foreach(src ${PTVK_SHADER_SOURCES})
  get_filename_component(fname ${src} NAME)
  string(MAKE_C_IDENTIFIER ${fname} ident)
  set(out ${PTVK_SHADER_DIR}/${ident}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Vulkan::glslangValidator --target-env vulkan1.2 --quiet -I${CMAKE_SOURCE_DIR}/shaders
            --depfile ${out}.d --vn spv_${ident} -o ${out} ${src}
    DEPENDS ${src}
    DEPFILE ${out}.d
    COMMENT "GLSL ${fname}"
    VERBATIM)
  list(APPEND PTVK_SHADER_HEADERS ${out})
  string(APPEND PTVK_SHADER_INCLUDES "#include \"${ident}.h\"\n")
  string(APPEND PTVK_SHADER_TABLE "    {\"${fname}\", spv_${ident}, sizeof(spv_${ident}) / sizeof(std::uint32_t)},\n")
endforeach()
configure_file(${CMAKE_SOURCE_DIR}/engine/vk/ShaderBlobs.cpp.in ${PTVK_SHADER_DIR}/ShaderBlobs.cpp @ONLY)
add_custom_target(ptvk_shaders DEPENDS ${PTVK_SHADER_HEADERS})

# ---------------------------------------------------------------- engine: Vulkan, images, reference, metrics
add_library(ptvk_engine STATIC ${PTVK_GPU_SOURCES} ${PTVK_SHADER_DIR}/ShaderBlobs.cpp)
add_dependencies(ptvk_engine ptvk_shaders)
target_include_directories(ptvk_engine PRIVATE ${PTVK_SHADER_DIR})
target_compile_options(ptvk_engine PRIVATE ${PTVK_WARNINGS})
target_link_libraries(ptvk_engine PUBLIC ptvk_base Vulkan::Vulkan OpenEXR::OpenEXR PkgConfig::STB ${CMAKE_DL_LIBS})

# ---------------------------------------------------------------- Python module
if(PTVK_PYTHON)
  add_subdirectory(python)
endif()

# ---------------------------------------------------------------- CLI
# engine/app without main.cpp is a library, so the unit tests link the same
# app code (the explorer's camera controller) the binary does.
add_library(ptvk_app STATIC ${PTVK_APP_SOURCES})
target_compile_options(ptvk_app PRIVATE ${PTVK_WARNINGS})
# GLFW is for the explorer's window only: the engine libraries stay free of it.
find_package(glfw3 REQUIRED)
target_link_libraries(ptvk_app PUBLIC ptvk_engine PRIVATE glfw)
target_compile_definitions(ptvk_app PRIVATE PTVK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(ptvk ${CMAKE_SOURCE_DIR}/engine/app/main.cpp)
target_compile_options(ptvk PRIVATE ${PTVK_WARNINGS})
target_link_libraries(ptvk PRIVATE ptvk_app)
target_compile_definitions(ptvk PRIVATE PTVK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# ---------------------------------------------------------------- tests
if(PTVK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
