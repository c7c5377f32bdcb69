# slam/objects: association statistics, outlier filters, initial pose, Ceres cost
# functors and the per-object optimisation (SPEC 2.2 - 2.6), the class-to-shape table.
find_package(Ceres REQUIRED)
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/background_filters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/centroid_t_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/circle_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fit_object_points.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initial_pose.cpp
  ${CMAKE_CURRENT_LIST_DIR}/isolation_forest.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mann_whitney.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motion_iou.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_parameters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/optimise_object.cpp
  ${CMAKE_CURRENT_LIST_DIR}/projected_iou.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robust_faces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shape_fallback.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shape_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/slice_refinement.cpp
  ${CMAKE_CURRENT_LIST_DIR}/student_t.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tight_box.cpp
  ${CMAKE_CURRENT_LIST_DIR}/observation_consistency.cpp
  ${CMAKE_CURRENT_LIST_DIR}/top_view_outline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/welch_t_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/yaw_line_score.cpp
)
target_link_libraries(activemap_slam PUBLIC Ceres::ceres yaml-cpp)
