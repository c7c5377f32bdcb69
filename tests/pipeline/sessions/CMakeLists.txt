# The sessions end to end on the simulator (EGL on llvmpipe, the real tracker and mapper):
# mapping over a frame source (frames skipped unread, bad frames passed over), tracking, and
# a whole exploration through an arm that is not hw::SimArm.
activemap_add_test(pipeline_sessions_tests
  SOURCES test_mapping_session.cpp test_exploration_session.cpp test_living_map.cpp test_object_history.cpp
  LIBS activemap_pipeline)
target_include_directories(pipeline_sessions_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
