# Three test binaries, each a CTest label:
#   unit   - CPU only (parsers, tangent math, image analysis): no GL, no shared assets
#   gl     - headless rendering through EGL (llvmpipe in CI), on scenes our own code generates
#   assets - tests on ../shared/assets (or $LUCERNA_ASSETS); they report SKIPPED when the folder is absent
#   app    - the lucerna executable end to end (CLI, errors, exit codes)
#   gl_assets - rendering the shared scenes: labels gl and assets both
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(lucerna_test_support STATIC ${support_sources})
target_include_directories(lucerna_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# meshoptimizer and Draco encode the compressed glTF test files (the loader only decodes).
target_link_libraries(lucerna_test_support PUBLIC lucerna_lib GTest::gtest PkgConfig::STB
  PRIVATE lucerna_warnings meshoptimizer::meshoptimizer draco::draco)
target_compile_definitions(lucerna_test_support PRIVATE LUCERNA_EXE="$<TARGET_FILE:lucerna>" LUCERNA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(group unit gl assets gl_assets app app_assets)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(lucerna_${group}_tests ${sources})
  string(REPLACE "_" ";" labels ${group})
  # tinyobjloader is the oracle of the differential tests only; the loader does not use it.
  target_link_libraries(lucerna_${group}_tests PRIVATE lucerna_test_support lucerna_warnings GTest::gtest_main
    tinyobjloader::tinyobjloader)
  target_compile_definitions(lucerna_${group}_tests PRIVATE
    LUCERNA_EXE="$<TARGET_FILE:lucerna>" LUCERNA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(group MATCHES "^app")
    add_dependencies(lucerna_${group}_tests lucerna)  # these tests run the executable
  endif()
  if(group STREQUAL "unit")
    # The bench's time-left estimate is plain C++ compiled into the executable (not lucerna_lib): test it here.
    target_sources(lucerna_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/app/bench/run_estimate.cpp)
  endif()
  gtest_discover_tests(lucerna_${group}_tests
    TEST_PREFIX "${group}."
    PROPERTIES LABELS "${labels}"
    DISCOVERY_TIMEOUT 60)
endforeach()
