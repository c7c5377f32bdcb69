# The AR physics world while the arm works (issue 16). Included by pipeline/CMakeLists.txt.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/arm_ar_world.cpp
)
