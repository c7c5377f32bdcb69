# The Open3D peer for make bench: RGB-D odometry (hybrid term, frame-to-frame) on the same
# TUM frames. Configured only when Open3D is installed (scripts/install-bench-deps.sh) and
# EXCLUDE_FROM_ALL: the default target (make test) never compiles Open3D code;
# scripts/bench.sh builds it explicitly (cmake --build build --target peer_open3d_odometry).
# Added by the tests/<room>/<module>/CMakeLists.txt glob of tests/CMakeLists.txt.
if(NOT ACTIVEMAP_BUILD_BENCH)
  return()
endif()
option(ACTIVEMAP_BENCH_PEER "Build the Open3D tracking peer when Open3D is installed" ON)
if(NOT ACTIVEMAP_BENCH_PEER)
  return()
endif()
find_package(Open3D QUIET)
if(NOT Open3D_FOUND)
  message(STATUS "Open3D not found: peer_open3d_odometry is not built (scripts/install-bench-deps.sh)")
  return()
endif()
add_executable(peer_open3d_odometry EXCLUDE_FROM_ALL open3d_odometry.cpp)
# Open3D's headers are not -Werror clean: our warning set is not applied to this program.
target_link_libraries(peer_open3d_odometry PRIVATE Open3D::Open3D activemap_hw nlohmann_json::nlohmann_json)
