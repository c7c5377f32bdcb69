# Recorded and scripted RGB-D input for tracking: TUM RGB-D folders, ROS 1 bags
# (rosbag_storage) and the simulator along a scripted camera path with the arm's FK prior;
# labelled PCD clouds (mOSD). Included by hw/CMakeLists.txt.
target_sources(activemap_hw PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/timestamp_association.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tum_folder_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tum_frame_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_image_messages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rosbag_frame_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rosbag_record_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rosbag_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/labelled_pcd_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detection_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../sim/camera_path.cpp
)

# ROS 1 bags through Debian's librosbag-storage-dev. Its CMake config pulls in ROS 2's
# ament machinery (through pluginlib) and its pkg-config file needs a pluginlib.pc Debian
# does not ship, so the headers and libraries are found directly (bag.h includes pluginlib,
# whose headers sit in per-package folders) into the interface target activemap_rosbag_storage
# (which the tests' sensor_msgs tool uses too).
find_path(ACTIVEMAP_ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
set(ACTIVEMAP_ROSBAG_INCLUDE_DIRS ${ACTIVEMAP_ROSBAG_INCLUDE_DIR})
foreach(header pluginlib/class_loader.hpp class_loader/multi_library_class_loader.hpp rcutils/allocator.h
               rcpputils/shared_library.hpp ament_index_cpp/get_package_prefix.hpp)
  get_filename_component(pkg ${header} DIRECTORY)
  find_path(ACTIVEMAP_${pkg}_INCLUDE_DIR ${header} PATH_SUFFIXES ${pkg} REQUIRED NO_CACHE)
  list(APPEND ACTIVEMAP_ROSBAG_INCLUDE_DIRS ${ACTIVEMAP_${pkg}_INCLUDE_DIR})
endforeach()
set(ACTIVEMAP_ROSBAG_LIBRARIES)
foreach(lib rosbag_storage rostime roscpp_serialization cpp_common console_bridge boost_filesystem)
  find_library(ACTIVEMAP_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND ACTIVEMAP_ROSBAG_LIBRARIES ${ACTIVEMAP_${lib}_LIBRARY})
endforeach()
add_library(activemap_rosbag_storage INTERFACE)
target_include_directories(activemap_rosbag_storage SYSTEM INTERFACE ${ACTIVEMAP_ROSBAG_INCLUDE_DIRS})
target_link_libraries(activemap_rosbag_storage INTERFACE ${ACTIVEMAP_ROSBAG_LIBRARIES})
target_link_libraries(activemap_hw PRIVATE activemap_rosbag_storage)
