activemap_add_test(test_cli
  SOURCES test_cli.cpp
  LIBS activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(test_cli activemap)
