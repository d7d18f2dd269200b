# Benchmarks: timed runs that write tables (bench/results/*.md). Not tests: they assert nothing
# about time; they report ratios against a baseline measured in the same process.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS _bench_sources)
  get_filename_component(n ${src} NAME_WE)
  add_executable(${n} ${src})
  target_link_libraries(${n} PRIVATE fsci::coupling)
  target_compile_definitions(${n} PRIVATE FSCI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(benchmark_FOUND)
    target_link_libraries(${n} PRIVATE benchmark::benchmark)
  endif()
  fsci_warnings(${n})
endforeach()
