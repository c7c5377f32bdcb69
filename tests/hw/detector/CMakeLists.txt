# The simulator's detector models: the scene's detector.model (jitter | onnx, FastestDet
# through OpenCV DNN on the renders), the jitter model's fitted extensions, the
# calibration statistics and fit (hw/sim/detector_calibration.hpp), detector-stats' CLI.
activemap_add_test(test_hw_detector_model
  SOURCES test_detector_model.cpp test_detector_calibration.cpp
  LIBS activemap_hw opencv_imgproc nlohmann_json::nlohmann_json)
target_include_directories(test_hw_detector_model PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(test_hw_detector_model activemap)
