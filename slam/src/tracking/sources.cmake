# Camera tracking (SPEC 2.1): frames (ORB, lines, depth), tracking (matching, PnP, pose
# refinement, dense depth alignment, keyframes, local BA, relocalisation) and trajectory metrics.
# Included by slam/CMakeLists.txt.
find_package(Ceres REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d calib3d ximgproc)

target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/../frames/orb_extractor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../frames/line_extractor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../frames/feature_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cost_functions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/local_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/feature_matcher.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pnp_ransac.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_lm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_refiner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/depth_pyramid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/depth_icp.cpp
  ${CMAKE_CURRENT_LIST_DIR}/keyframe_selector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/relocaliser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/local_bundle_adjustment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker.cpp
  # trajectory metrics live in eval/ (its sources.cmake belongs to the object metrics)
  ${CMAKE_CURRENT_LIST_DIR}/../eval/trajectory_metrics.cpp
)
# The cost functors are public headers (tests differentiate them), so Ceres is public.
target_link_libraries(activemap_slam PUBLIC Ceres::ceres opencv_features2d opencv_calib3d
                                     PRIVATE opencv_imgproc opencv_ximgproc)
