# Camera tracking: cost functors, dense depth alignment (Jacobians against numeric differentiation), PnP, pose
# refinement (the written-out LM against Ceres), local BA, keyframes, relocalisation, trajectory metrics, the tracker on
# synthetic scenes, bad frames, and a few real TUM frames (skipped when the data is absent).
activemap_add_test(slam_tracking_tests
  SOURCES
    test_cost_functions.cpp
    test_trajectory_metrics.cpp
    test_geometry_solvers.cpp
    test_pose_lm.cpp
    test_features.cpp
    test_tracker.cpp
    test_depth_icp.cpp
  LIBS activemap_slam opencv_imgproc opencv_imgcodecs)
target_include_directories(slam_tracking_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
