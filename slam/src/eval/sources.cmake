# slam/eval: object-map metrics (SPEC 6). trajectory_metrics.cpp belongs to the tracking part.
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/object_solid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hungarian.cpp
  ${CMAKE_CURRENT_LIST_DIR}/convex_polyhedron.cpp
  ${CMAKE_CURRENT_LIST_DIR}/iou_footprint.cpp
  ${CMAKE_CURRENT_LIST_DIR}/iou_solid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_solids.cpp
  ${CMAKE_CURRENT_LIST_DIR}/paired_difference.cpp
)
