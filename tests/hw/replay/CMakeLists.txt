# Replay input: TUM RGB-D folders (good and bad), real TUM frames through the tracker
# (skipped without ../shared/data), the simulated sequence with the arm prior, the
# textureless simulated desk tracked on depth.
activemap_add_test(hw_replay_tests
  SOURCES test_tum_folder_reader.cpp test_tum_tracking.cpp test_sim_sequence.cpp test_textureless_tracking.cpp
  LIBS activemap_hw opencv_imgcodecs)
target_include_directories(hw_replay_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# Labelled PCD clouds (mOSD; the real files are skipped without ../shared/data).
activemap_add_test(hw_labelled_pcd_tests
  SOURCES test_labelled_pcd_reader.cpp
  LIBS activemap_hw)
target_include_directories(hw_labelled_pcd_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
