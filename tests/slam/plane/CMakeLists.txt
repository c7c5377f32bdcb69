activemap_add_test(test_slam_plane
  SOURCES test_table_plane_fit.cpp
  LIBS activemap_slam)
