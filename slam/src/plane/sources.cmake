# The table plane: RANSAC through PCL (only the components used, so VTK stays out).
# (segmentation would pull in the 2d module and with it VTK, so RANSAC is used directly.)
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)
target_sources(activemap_slam PRIVATE ${CMAKE_CURRENT_LIST_DIR}/table_plane_fit.cpp)
target_include_directories(activemap_slam SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(activemap_slam PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES})
