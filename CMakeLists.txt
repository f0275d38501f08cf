cmake_minimum_required(VERSION 3.22)
project(lucerna VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LUCERNA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUCERNA_BUILD_TESTS "Build the test suite" ON)
option(LUCERNA_BUILD_BENCH "Build the benchmarks" ON)
option(LUCERNA_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(LUCERNA_BUILD_VIEWER "Build the GLFW/ImGui viewer" ON)

add_library(lucerna_warnings INTERFACE)
target_compile_options(lucerna_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wno-missing-field-initializers)

if(LUCERNA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LUCERNA_BUILD_FUZZ)
  # Instrument the library too, so the fuzzer sees coverage inside the parsers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
# tinyobjloader: the oracle of the differential test and fuzz target and load_bench's baseline; lucerna_lib does not
# link it.
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(meshoptimizer REQUIRED)  # decoders for glTF EXT_meshopt_compression
find_package(draco REQUIRED)          # decoder for glTF KHR_draco_mesh_compression
find_package(CLI11 REQUIRED)
# tinygltf: Debian's libtinygltf-dev header; we compile its implementation ourselves (src/assets/tinygltf_impl.cpp).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)

# Where the renderer finds its shaders and the shared test assets by default (both overridable at run time by
# LUCERNA_SHADER_DIR and LUCERNA_ASSETS).
set(LUCERNA_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
set(LUCERNA_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/assets")

add_subdirectory(src)
if(LUCERNA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LUCERNA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LUCERNA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
