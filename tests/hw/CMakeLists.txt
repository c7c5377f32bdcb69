activemap_add_test(test_hw_scene
  SOURCES test_scene_loader.cpp test_scene_observer.cpp test_obj_mesh_loader.cpp
  LIBS activemap_hw)
target_include_directories(test_hw_scene PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_sensor
  SOURCES test_sensor_noise.cpp test_sensor_noise_fast.cpp test_sim_detector.cpp
  LIBS activemap_hw)
activemap_add_test(test_hw_sim_camera
  SOURCES test_sim_camera.cpp
  LIBS activemap_hw opencv_imgcodecs opencv_imgproc)
target_include_directories(test_hw_sim_camera PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_init_views_reachable
  SOURCES test_init_views_reachable.cpp
  LIBS activemap_hw)
target_include_directories(test_hw_init_views_reachable PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_replay_detections
  SOURCES test_replay_detections.cpp
  LIBS activemap_hw opencv_imgcodecs)
target_include_directories(test_hw_replay_detections PRIVATE ${CMAKE_SOURCE_DIR}/tests)
activemap_add_test(test_hw_sim_camera_arm
  SOURCES test_sim_camera_arm.cpp
  LIBS activemap_hw opencv_imgproc)
target_include_directories(test_hw_sim_camera_arm PRIVATE ${CMAKE_SOURCE_DIR}/tests)
