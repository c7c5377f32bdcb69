# activemap devices, track --live and map --live end to end: the clean "no device" exits,
# the option errors, and whole runs on OpenNI2's test device "Dummy" (max frames and Ctrl-C;
# skipped where its driver is not installed).
activemap_add_test(app_live_tests
  SOURCES test_live_commands.cpp
  LIBS activemap_hw nlohmann_json::nlohmann_json)
target_include_directories(app_live_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(app_live_tests PRIVATE
  OPENNI2_DUMMY_DRIVER="/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/OpenNI2/Drivers/libDummyDevice.so")
add_dependencies(app_live_tests activemap)
