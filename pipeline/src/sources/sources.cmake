# Pose sources (tracked, a trajectory, the arm's FK) and their keyframe gate. Included by
# pipeline/CMakeLists.txt.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/keyframe_gate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_sources.cpp
)
