# The grasp contact world (issue 8): Bullet for real, the gripper's pads on force-limited
# sliders, objects with true sizes and masses.
activemap_add_test(physics_grasp_tests
  SOURCES test_grasp_world.cpp
  LIBS activemap_physics)
