# libFuzzer targets (clang only): each fuzz/*.cpp defines LLVMFuzzerTestOneInput.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(tinyobjloader REQUIRED)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE lucerna_lib)
endforeach()
# The differential target compares with tinyobjloader, the test oracle (the loader itself does not use it).
target_sources(fuzz_obj_differential PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/obj_oracle.cpp)
target_include_directories(fuzz_obj_differential PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fuzz_obj_differential PRIVATE tinyobjloader::tinyobjloader)
