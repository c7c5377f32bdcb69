# The truth of a recording: the truth-objects file (its reader and its errors) and the
# evaluation that aligns a tracked map to the ground truth and scores it.
activemap_add_test(pipeline_truth_tests
  SOURCES test_truth_objects.cpp test_recording_evaluation.cpp
  LIBS activemap_pipeline)
