# activemap map --truth on a recorded folder: the real excerpt's truth file against an
# independent measurement of its depth (desk_depth_boxes), the map scored with
# ground-truth and with tracked (aligned) poses, and the bad truth files.
activemap_add_test(app_map_truth_tests
  SOURCES desk_depth_boxes.cpp test_truth_file.cpp test_map_truth_cli.cpp
  LIBS activemap_pipeline activemap_hw activemap_slam nlohmann_json::nlohmann_json opencv_calib3d opencv_imgproc)
target_include_directories(app_map_truth_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_map_truth_tests activemap)
