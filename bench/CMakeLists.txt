# Benchmarks: never part of the test run. Each bench/*.cpp is its own executable.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lucerna_lib lucerna_warnings tinyobjloader::tinyobjloader)
endforeach()
