# The object mapper's pipeline pieces (detection points, ...).
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/border_leads.cpp
  ${CMAKE_CURRENT_LIST_DIR}/box_segmentation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detection_points.cpp
  ${CMAKE_CURRENT_LIST_DIR}/incremental_isolation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_lines.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_mapper.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_voxels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/occluded_sides.cpp
  ${CMAKE_CURRENT_LIST_DIR}/on_table_alignment.cpp)
