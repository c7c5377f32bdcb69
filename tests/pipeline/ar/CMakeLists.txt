# The AR physics world while the arm works (pipeline/src/ar, issue 16): the arm pushes a
# virtual body and keeps its path; a virtual body on a lifted box ends on the desk; the arm
# hides virtual models in the observer camera (the analytic projection minus the link).
activemap_add_test(pipeline_ar_tests
  SOURCES test_arm_ar_world.cpp test_arm_occlusion.cpp
  LIBS activemap_pipeline)
target_include_directories(pipeline_ar_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/hw/grasp)
