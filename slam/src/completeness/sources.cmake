# slam/completeness: observation completeness (SPEC 3): the surface grids of the map's
# solids, their log-odds updates per keyframe, entropy, and the ray-cast prediction for a
# candidate view (docs/completeness.md).
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cell_entropy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grid_carry_over.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solid_raycast.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grid_visibility.cpp
  ${CMAKE_CURRENT_LIST_DIR}/completeness_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/completeness_predict.cpp
)
