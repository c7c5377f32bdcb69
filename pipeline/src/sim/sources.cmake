# The simulator's adapters: the rig (wrist camera, arm, detector, workspace) and the
# evaluation by the scene's truth. The only pipeline sources that know the simulator.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/scene_evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulated_rig.cpp
)
