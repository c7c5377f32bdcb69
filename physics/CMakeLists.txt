# physics: Bullet worlds built from the object map. May use slam/geometry and slam/map.
# It gets its sources with the physics issue; until then it is an interface target so
# that the link arrows (hw -> physics -> slam) are already stated.
add_library(activemap_physics INTERFACE)
target_link_libraries(activemap_physics INTERFACE activemap_slam)
