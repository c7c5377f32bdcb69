# hw: the robot's body (cameras, arm, detectors) and its backends. May use slam, render, physics.
add_library(activemap_hw STATIC
  src/asset_paths.cpp
  src/frame_check.cpp
  src/sim/scene.cpp
  src/sim/scene_loader.cpp
  src/sim/yaml_field_reader.cpp
  src/sim/obj_mesh_loader.cpp
  src/sim/sensor_noise.cpp
  src/sim/sensor_noise_normal_stream.cpp
  src/sim/sensor_noise_depth_row.cpp
  src/sim/sensor_noise_reference.cpp
  src/sim/sim_detector.cpp
  src/sim/detector_calibration.cpp
  src/sim/sim_camera.cpp
  src/sim/sim_frame_prefetch.cpp
  src/sim/wrist_camera.cpp
  src/sim/ground_truth.cpp
  src/sim/frame_writer.cpp
  src/replay/detection_file.cpp
  src/replay/fastestdet_detector.cpp
)
target_include_directories(activemap_hw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(activemap_hw PRIVATE
  ACTIVEMAP_ASSET_DIR="${ACTIVEMAP_ASSET_DIR}"
  ACTIVEMAP_SHARED_DATA_DIR="${ACTIVEMAP_SHARED_DATA_DIR}")
target_link_libraries(activemap_hw
  PUBLIC activemap_slam activemap_render activemap_physics
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader
          opencv_imgproc opencv_imgcodecs opencv_dnn)
activemap_target_defaults(activemap_hw)

# Each backend folder with a sources.cmake (arm/: URDF + KDL kinematics, IK, collision,
# paths, candidate views; replay/: recorded data) adds its own sources and libraries.
file(GLOB ACTIVEMAP_HW_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/sources.cmake)
foreach(part ${ACTIVEMAP_HW_PARTS})
  include(${part})
endforeach()
# The depth model's row kernel has SIMD clones that must round exactly as the scalar code.
set_source_files_properties(src/sim/sensor_noise_depth_row.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
