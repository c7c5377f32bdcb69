# slam: the core. Uses only third-party libraries (no devices, no GL).
add_library(activemap_slam STATIC
  src/geometry/pose.cpp
  src/geometry/footprint.cpp
  src/geometry/solid_mesh.cpp
  src/io/atomic_file.cpp
  src/io/regular_file.cpp
  src/io/image_header.cpp
  src/nbv/init_views.cpp
)
target_include_directories(activemap_slam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(activemap_slam PUBLIC Eigen3::Eigen opencv_core)
activemap_target_defaults(activemap_slam)

# Each module folder with a sources.cmake (tracking/, objects/, eval/, ...) adds its own
# sources and libraries to activemap_slam.
file(GLOB ACTIVEMAP_SLAM_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/sources.cmake)
foreach(part ${ACTIVEMAP_SLAM_PARTS})
  include(${part})
endforeach()
