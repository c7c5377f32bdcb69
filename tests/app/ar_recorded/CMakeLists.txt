# activemap ar over recorded frames (TUM fr1_xyz): a model placed on the table through a
# pixel of the first frame rests on the fitted table plane, one video frame per input
# frame, the contact sheet and frame log; bad pixels and options exit 2.
activemap_add_test(app_ar_recorded_tests
  SOURCES test_ar_recorded_cli.cpp
  LIBS activemap_render activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_ar_recorded_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_ar_recorded_tests activemap)
