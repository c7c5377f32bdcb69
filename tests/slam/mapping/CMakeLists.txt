activemap_add_test(test_slam_mapping
  SOURCES test_border_leads.cpp test_detection_points.cpp test_object_mapper.cpp test_occluded_sides.cpp
  LIBS activemap_slam)
