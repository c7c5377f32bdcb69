find_package(TinyGLTF REQUIRED)
activemap_add_test(test_slam_map
  SOURCES test_object_map.cpp test_desk_occupancy.cpp
  LIBS activemap_slam TinyGLTF::TinyGLTF)
target_include_directories(test_slam_map PRIVATE ${CMAKE_SOURCE_DIR}/tests)
