# physics::World on real Bullet: the build's precision, mass properties, free fall,
# resting, the drop onto a mapped cylinder, map sync, a world whose up is not +z, bad input.
activemap_add_test(physics_world_tests
  SOURCES
    test_bullet_build.cpp
    test_mass_properties.cpp
    test_world_motion.cpp
    test_world_drop.cpp
    test_world_sync_map.cpp
    test_world_invalid.cpp
    test_world_up.cpp
    test_world_kinematic.cpp
    test_world_push.cpp
  LIBS activemap_physics)
# The mass-property tests reach the room's private helper.
target_include_directories(physics_world_tests PRIVATE ${CMAKE_SOURCE_DIR}/physics/src ${CMAKE_CURRENT_SOURCE_DIR})
