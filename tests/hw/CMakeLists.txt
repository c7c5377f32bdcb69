activemap_add_test(test_hw_scene
  SOURCES test_scene_loader.cpp test_scene_observer.cpp test_obj_mesh_loader.cpp
  LIBS activemap_hw)
target_include_directories(test_hw_scene PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_sensor
  SOURCES test_sensor_noise.cpp test_sensor_noise_fast.cpp test_sim_detector.cpp
  LIBS activemap_hw)
activemap_add_test(test_hw_sim_camera
  SOURCES test_sim_camera.cpp test_sim_frame_prefetch.cpp
  LIBS activemap_hw opencv_imgcodecs opencv_imgproc)
target_include_directories(test_hw_sim_camera PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_init_views_reachable
  SOURCES test_init_views_reachable.cpp
  LIBS activemap_hw)
target_include_directories(test_hw_init_views_reachable PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_household_scenes
  SOURCES test_household_scenes.cpp
  LIBS activemap_hw)
target_include_directories(test_hw_household_scenes PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_replay_detections
  SOURCES test_replay_detections.cpp
  LIBS activemap_hw opencv_imgcodecs)
target_include_directories(test_hw_replay_detections PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_sim_camera_arm
  SOURCES test_sim_camera_arm.cpp
  LIBS activemap_hw opencv_imgproc)
target_include_directories(test_hw_sim_camera_arm PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# The committed mug mesh is what scripts/make_mug_mesh.py writes (issue 17).
add_test(NAME MugMesh.ScriptWritesTheCommittedFiles
         COMMAND sh -c "d=$(mktemp -d) && python3 scripts/make_mug_mesh.py --out $d >/dev/null && \
cmp $d/mug.obj assets/models/household/own/mug/mug.obj && cmp $d/mug.mtl assets/models/household/own/mug/mug.mtl; \
r=$?; rm -rf $d; exit $r"
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
