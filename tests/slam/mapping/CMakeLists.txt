activemap_add_test(test_slam_mapping
  SOURCES test_border_leads.cpp test_detection_points.cpp test_incremental_isolation.cpp test_object_mapper.cpp
          test_object_voxels.cpp
          test_occluded_sides.cpp test_real_size_objects.cpp test_on_table_alignment.cpp
  LIBS activemap_slam)
