# The error convention (Status / Result) and the sessions' options as data (run.json, --config).
activemap_add_test(pipeline_config_tests
  SOURCES test_status.cpp test_options_io.cpp
  LIBS activemap_pipeline)
target_include_directories(pipeline_config_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
