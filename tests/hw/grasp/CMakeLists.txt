# Grasp planning (issue 8): the gripper's geometry from the MICO URDF, grasp candidates,
# reachability and collision with the real KDL / FCL arm; and the simulator's side of
# execution (issue 14): map objects matched to the scene's true objects, and the simulator's
# hw::Manipulator in the real Bullet grasp world.
activemap_add_test(hw_grasp_tests
  SOURCES
    test_gripper_geometry.cpp
    test_grasp_planner.cpp
    test_map_scene_match.cpp
    test_sim_manipulator.cpp
  LIBS activemap_hw)
