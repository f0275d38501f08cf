# lucerna_lib: everything but the executable's entry point. Folders are layers:
#   core -> assets -> gl -> render -> scene -> app
file(GLOB_RECURSE LUCERNA_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(FILTER LUCERNA_LIB_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
list(FILTER LUCERNA_LIB_SOURCES EXCLUDE REGEX ".*/app/viewer/.*")
list(FILTER LUCERNA_LIB_SOURCES EXCLUDE REGEX ".*/app/bench/.*")

add_library(lucerna_lib STATIC ${LUCERNA_LIB_SOURCES})
target_include_directories(lucerna_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lucerna_lib PUBLIC
  LUCERNA_DEFAULT_SHADER_DIR="${LUCERNA_SHADER_DIR}"
  LUCERNA_DEFAULT_ASSETS_DIR="${LUCERNA_ASSETS_DIR}"
  LUCERNA_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(lucerna_lib
  PUBLIC glm::glm PkgConfig::EPOXY nlohmann_json::nlohmann_json
  PRIVATE lucerna_warnings PkgConfig::STB PkgConfig::EGL Threads::Threads)

set(LUCERNA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
file(GLOB_RECURSE LUCERNA_BENCH_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/bench/*.cpp)
list(APPEND LUCERNA_APP_SOURCES ${LUCERNA_BENCH_CMD_SOURCES})
if(LUCERNA_BUILD_VIEWER)
  file(GLOB_RECURSE LUCERNA_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/*.cpp)
  list(APPEND LUCERNA_APP_SOURCES ${LUCERNA_VIEWER_SOURCES})
endif()
add_executable(lucerna ${LUCERNA_APP_SOURCES})
target_link_libraries(lucerna PRIVATE lucerna_lib lucerna_warnings)
target_link_libraries(lucerna_lib PUBLIC CLI11::CLI11)
if(LUCERNA_BENCH_CMD_SOURCES)
  target_compile_definitions(lucerna PRIVATE LUCERNA_HAS_BENCH=1)
endif()
if(LUCERNA_BUILD_VIEWER AND LUCERNA_VIEWER_SOURCES)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  target_compile_definitions(lucerna PRIVATE LUCERNA_HAS_VIEWER=1)
  target_link_libraries(lucerna PRIVATE glfw PkgConfig::IMGUI)
endif()
