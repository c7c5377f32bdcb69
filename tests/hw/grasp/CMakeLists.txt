# Grasp planning (issue 8): the gripper's geometry from the MICO URDF, grasp candidates,
# reachability and collision with the real KDL / FCL arm.
activemap_add_test(hw_grasp_tests
  SOURCES
    test_gripper_geometry.cpp
    test_grasp_planner.cpp
    test_pick_session.cpp
  LIBS activemap_hw)
