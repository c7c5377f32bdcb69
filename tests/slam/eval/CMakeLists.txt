# slam/eval object metrics: IoUs with known answers, Hungarian, YAE symmetry, scene metrics.
activemap_add_test(slam_eval_object_tests
  SOURCES
    test_hungarian.cpp
    test_iou_solid.cpp
    test_iou_footprint.cpp
    test_object_metrics.cpp
    test_paired_difference.cpp
  LIBS activemap_slam)
