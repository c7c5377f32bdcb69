# Recorded and scripted RGB-D input for tracking: TUM RGB-D folders and the simulator along a
# scripted camera path with the arm's FK prior; labelled PCD clouds (mOSD). Included by
# hw/CMakeLists.txt.
target_sources(activemap_hw PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/tum_folder_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tum_frame_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/labelled_pcd_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detection_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../sim/camera_path.cpp
)
