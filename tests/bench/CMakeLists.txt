find_package(benchmark REQUIRED)
# Every tests/bench/bench_*.cpp is one Google Benchmark binary, bin/bench_<name>;
# scripts/bench.sh runs them all and writes docs/results.md.
file(GLOB ACTIVEMAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${ACTIVEMAP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE activemap_pipeline activemap_hw activemap_render activemap_slam
                                        benchmark::benchmark spdlog::spdlog)
  target_compile_definitions(${name} PRIVATE ACTIVEMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  activemap_target_defaults(${name})
endforeach()
