# Google Benchmark programs: bench/*_bench.cpp -> bench_NAME.
find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE meshcore benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE MESHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
