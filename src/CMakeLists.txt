# Folders are layers, each its own library linking only the layers it may use:
#
#   core  <-  assets  <-  scene  <-  render  <-  app (lucerna)
#   core  <-  gl      <-----------   render
#
# core, assets and scene are CPU-only. A layer also sees only its allowed folders as include roots (a folder of
# symlinks per layer under the build tree), so `#include "render/..."` in src/scene fails to compile rather than
# quietly coupling the layers. tests/unit/layering_test.cpp checks the same rule over the sources.
set(LAYER_ROOT ${CMAKE_BINARY_DIR}/layers)
function(lucerna_layer name)
  cmake_parse_arguments(L "" "" "SEES" ${ARGN})
  set(root ${LAYER_ROOT}/${name})
  file(MAKE_DIRECTORY ${root})
  foreach(folder ${L_SEES})
    if(NOT EXISTS ${root}/${folder})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
    endif()
  endforeach()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(lucerna_${name} STATIC ${sources})
  target_include_directories(lucerna_${name} PUBLIC ${root})
  target_link_libraries(lucerna_${name} PRIVATE lucerna_warnings)
endfunction()

lucerna_layer(core SEES core)
target_compile_definitions(lucerna_core PUBLIC
  LUCERNA_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)
# The checkout's paths reach only core/paths.cpp: every other object compiles the same in any checkout (ccache).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "LUCERNA_DEFAULT_SHADER_DIR=\"${LUCERNA_SHADER_DIR}\";LUCERNA_DEFAULT_ASSETS_DIR=\"${LUCERNA_ASSETS_DIR}\"")
target_link_libraries(lucerna_core PUBLIC glm::glm PRIVATE PkgConfig::STB)

lucerna_layer(assets SEES core assets)
target_link_libraries(lucerna_assets PUBLIC lucerna_core PRIVATE PkgConfig::STB Threads::Threads nlohmann_json::nlohmann_json
  meshoptimizer::meshoptimizer draco::draco)
target_include_directories(lucerna_assets PRIVATE ${TINYGLTF_INCLUDE_DIR})
# Third-party implementation (tinygltf's, compiled once here): not ours to make warning-clean.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/assets/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")

lucerna_layer(scene SEES core assets scene)
target_link_libraries(lucerna_scene PUBLIC lucerna_assets PRIVATE nlohmann_json::nlohmann_json)

lucerna_layer(gl SEES core gl)
target_link_libraries(lucerna_gl PUBLIC lucerna_core PkgConfig::EPOXY PRIVATE PkgConfig::EGL)

lucerna_layer(render SEES core assets scene gl render)
# shaders/common/bindings.h is included by C++ and GLSL alike.
target_include_directories(lucerna_render PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(lucerna_render PUBLIC lucerna_gl lucerna_scene)

# The app layer: the commands (render, info, bench, view) around main().
file(GLOB_RECURSE LUCERNA_APP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(FILTER LUCERNA_APP_LIB_SOURCES EXCLUDE REGEX ".*/app/(main\\.cpp|viewer/.*|bench/.*)$")
add_library(lucerna_app STATIC ${LUCERNA_APP_LIB_SOURCES})
target_include_directories(lucerna_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucerna_app PUBLIC lucerna_render CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE lucerna_warnings)

# Everything but main(), for tests, benchmarks and fuzz targets.
add_library(lucerna_lib INTERFACE)
target_link_libraries(lucerna_lib INTERFACE lucerna_app)

set(LUCERNA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
file(GLOB_RECURSE LUCERNA_BENCH_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/bench/*.cpp)
list(APPEND LUCERNA_APP_SOURCES ${LUCERNA_BENCH_CMD_SOURCES})
if(LUCERNA_BUILD_VIEWER)
  file(GLOB_RECURSE LUCERNA_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/*.cpp)
  list(APPEND LUCERNA_APP_SOURCES ${LUCERNA_VIEWER_SOURCES})
endif()
add_executable(lucerna ${LUCERNA_APP_SOURCES})
target_link_libraries(lucerna PRIVATE lucerna_app lucerna_warnings)
if(LUCERNA_BENCH_CMD_SOURCES)
  target_compile_definitions(lucerna PRIVATE LUCERNA_HAS_BENCH=1
    LUCERNA_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_bench.py")
endif()
if(LUCERNA_BUILD_VIEWER AND LUCERNA_VIEWER_SOURCES)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  target_compile_definitions(lucerna PRIVATE LUCERNA_HAS_VIEWER=1)
  target_link_libraries(lucerna PRIVATE glfw PkgConfig::IMGUI)
endif()
