# activemap bench --shard K/N and bench-merge: two shards run through GNU parallel, merged,
# against the one-machine bench; the bad --shard values and bad merges.
activemap_add_test(app_bench_shard_tests
  SOURCES test_bench_shard.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(app_bench_shard_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_bench_shard_tests activemap)

# The bench's Table-1 section (issue 17) on a small real bench.
activemap_add_test(app_bench_table1_tests
  SOURCES test_bench_table1.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(app_bench_table1_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_bench_table1_tests activemap)
