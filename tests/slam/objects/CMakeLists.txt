# slam/objects: association statistics, filters, initial pose, cost functors (Jacobians
# against numeric differentiation), the per-object optimisation, the shape table.
activemap_add_test(slam_objects_tests
  SOURCES
    test_association.cpp
    test_statistics.cpp
    test_isolation_forest.cpp
    test_slice_refinement.cpp
    test_background_filters.cpp
    test_initial_pose.cpp
    test_circle_fit.cpp
    test_robust_faces.cpp
    test_cost_functors.cpp
    test_optimise_object.cpp
    test_shape_table.cpp
  LIBS activemap_slam)
