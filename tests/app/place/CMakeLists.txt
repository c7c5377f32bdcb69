# activemap place: a short blocks-into-cup run end to end (real planner, Bullet, renderer,
# video writer) on a hand-made map of the placement scene, and its bad input.
activemap_add_test(app_place_tests
  SOURCES test_place_cli.cpp
  LIBS activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_place_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_place_tests activemap)
