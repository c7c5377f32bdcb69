# The sessions: tracking, mapping (with the map builder they share) and exploration.
# Included by pipeline/CMakeLists.txt.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/default_assets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/living_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mapping_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracking_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/exploration_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_history.cpp
)
