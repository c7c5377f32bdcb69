# Placement (issue 8): task goals from the map's classes and sizes (not the truth), the
# place planner with the real KDL IK and FCL arm collision of the MICO, and the simulator's
# judgement of the goals in the real Bullet grasp world.
activemap_add_test(hw_place_tests
  SOURCES
    test_place_tasks.cpp
    test_place_planner.cpp
    test_place_goal.cpp
    test_sim_place_check.cpp
  LIBS activemap_hw)
target_include_directories(hw_place_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/hw/grasp)
