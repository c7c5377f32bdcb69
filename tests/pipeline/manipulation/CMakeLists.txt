# The pick and place sessions (pipeline/src/manipulation): their planning, order and map
# updates through a recording double of our own hw::Manipulator (no physics; the real
# planners, KDL and FCL), and the same sessions in the simulator's Bullet grasp world
# (hw::grasp::SimManipulator), judged by its truth.
activemap_add_test(pipeline_manipulation_tests
  SOURCES
    test_pick_session_planning.cpp
    test_place_session_planning.cpp
    test_pick_session_sim.cpp
    test_place_session_sim.cpp
  LIBS activemap_pipeline)
target_include_directories(pipeline_manipulation_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/hw/grasp)
