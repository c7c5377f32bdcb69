# Grasping: the gripper's geometry from the URDF, the grasp planner (candidates from a map
# object, reachability and collision with the arm, scores) and the grasp / place tasks run
# in the physics room's grasp world. Included by hw/CMakeLists.txt.
file(GLOB ACTIVEMAP_HW_GRASP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
target_sources(activemap_hw PRIVATE ${ACTIVEMAP_HW_GRASP_SOURCES})
