# activemap fit-clouds: the per-object fit of labelled clouds (ray-cast truth), the command
# end to end on a synthetic cloud, on bad input and on the real mOSD clouds (skipped
# without ../shared/data).
activemap_add_test(app_fit_clouds_tests
  SOURCES test_fit_clouds.cpp
  LIBS activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_fit_clouds_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_fit_clouds_tests PRIVATE MOSD_MIN_MEAN_IOU=0.5)
add_dependencies(app_fit_clouds_tests activemap)
