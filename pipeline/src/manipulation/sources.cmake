# The pick and place sessions: planning from the object map, execution through
# hw::Manipulator, the map following each pick and place. Included by pipeline/CMakeLists.txt.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/manipulation_events.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pick_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/place_session.cpp
)
