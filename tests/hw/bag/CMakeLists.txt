# ROS 1 bags: sensor_msgs/Image and CameraInfo conversions; bags written with RosbagWriter
# (synthetic and simulator frames) read back by RosbagFrameSource, and bad bags.
activemap_add_test(hw_rosbag_tests
  SOURCES test_ros_image_messages.cpp test_rosbag_frame_source.cpp
  LIBS activemap_hw opencv_imgproc)
target_include_directories(hw_rosbag_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# Interoperability with the real sensor_msgs (Debian's libsensor-msgs-dev, whose generated
# headers compile as C++17 only: the tool is built apart, without the project's C++20).
find_path(ACTIVEMAP_SENSOR_MSGS_INCLUDE_DIR sensor_msgs/Image.h)
if(ACTIVEMAP_SENSOR_MSGS_INCLUDE_DIR)
  add_executable(sensor_msgs_bag_tool sensor_msgs_bag_tool.cpp)
  set_target_properties(sensor_msgs_bag_tool PROPERTIES CXX_STANDARD 17)
  target_link_libraries(sensor_msgs_bag_tool PRIVATE activemap_rosbag_storage)
  activemap_add_test(hw_sensor_msgs_interop_tests
    SOURCES test_sensor_msgs_interop.cpp
    LIBS activemap_hw)
  target_include_directories(hw_sensor_msgs_interop_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(hw_sensor_msgs_interop_tests PRIVATE
    SENSOR_MSGS_BAG_TOOL="$<TARGET_FILE:sensor_msgs_bag_tool>")
  add_dependencies(hw_sensor_msgs_interop_tests sensor_msgs_bag_tool)
else()
  message(STATUS "sensor_msgs headers not found (libsensor-msgs-dev): the bag interoperability test is left out")
endif()
