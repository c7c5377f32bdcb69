# The object map and its files (map.json, map.glb).
find_package(nlohmann_json 3 REQUIRED)
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/object_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_glb.cpp
  ${CMAKE_CURRENT_LIST_DIR}/desk_occupancy.cpp)
target_link_libraries(activemap_slam PUBLIC nlohmann_json::nlohmann_json)
