# Placement (issue 8): the hollow cup of the grasp contact world holds a dropped block
# (real Bullet), where a solid cylinder of the same size does not.
activemap_add_test(physics_place_tests
  SOURCES test_hollow_cup.cpp
  LIBS activemap_physics)
