# A live RGB-D camera through OpenNI2 (libopenni2-dev; PrimeSense, Xtion, Kinect 1, Orbbec):
# the frame assembly (no device) and the OpenNI2 frame source. The OpenNI2 C++ API is used
# directly, not PCL's OpenNI2Grabber: libpcl_io links VTK, which the project keeps out.
# OpenNI2 stays private to hw: no public header includes OpenNI.h. Included by
# hw/CMakeLists.txt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENNI2 REQUIRED IMPORTED_TARGET GLOBAL libopenni2)
target_sources(activemap_hw PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/live_frame_assembly.cpp
  ${CMAKE_CURRENT_LIST_DIR}/openni2_frame_source.cpp
)
# OpenNI.h is third-party: its warnings are not ours.
target_include_directories(activemap_hw SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIRS})
target_link_libraries(activemap_hw PRIVATE PkgConfig::OPENNI2)
