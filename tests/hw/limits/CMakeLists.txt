# Bounded input (issue 19): every hw file reader refuses FIFOs, devices and folders with a
# message naming the file, and counts and ranges beyond the limits (docs/formats.md "Limits").
activemap_add_test(hw_input_limits_tests
  SOURCES test_bounded_readers.cpp test_scene_limits.cpp
  LIBS activemap_hw opencv_imgcodecs)
target_include_directories(hw_input_limits_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
