# Google Benchmark programs (never run as tests; docs/building.md says how to run them).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE cabledyn_core benchmark::benchmark benchmark::benchmark_main)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
  if(name MATCHES "^capi_")  # through the C ABI of the shared library
    target_link_libraries(${name} PRIVATE cabledyn)
    target_compile_definitions(${name} PRIVATE CABLEDYN_OC3_HOST_DECK="${CABLEDYN_OC3_HOST_DECK}")
  endif()
endforeach()
