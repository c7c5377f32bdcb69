# The truth of a recording (not the simulator's): the truth-objects file and the
# evaluation that scores a map against it. Included by pipeline/CMakeLists.txt.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/truth_objects.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recording_evaluation.cpp
)
