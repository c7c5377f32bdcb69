# Pose sources (trajectory interpolation, the arm's FK, the tracker) and their keyframe gate.
activemap_add_test(pipeline_sources_tests
  SOURCES test_pose_sources.cpp
  LIBS activemap_pipeline)
