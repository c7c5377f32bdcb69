# The live camera: frame assembly from synthetic driver buffers and intrinsics from a field
# of view (no device), and the OpenNI2 frame source through OpenNI2 itself: no device
# attached (the clean "no device" path) and OpenNI2's own test device "Dummy" (its
# libDummyDevice driver: 320x240 colour and millimetre depth at 30 Hz; skipped where that
# driver is not installed).
activemap_add_test(hw_live_tests
  SOURCES test_live_frame_assembly.cpp test_openni2_frame_source.cpp
  LIBS activemap_hw)
target_compile_definitions(hw_live_tests PRIVATE
  OPENNI2_DUMMY_DRIVER="/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/OpenNI2/Drivers/libDummyDevice.so")
