# AR (issue 7): glTF loading, the compositor's occlusion against analytic projections,
# video files and the contact sheet, the GLFW viewer under xvfb-run, `activemap ar`.
activemap_add_test(render_ar_tests
  SOURCES test_gltf_loader.cpp test_ar_compositor.cpp test_ar_occluders.cpp test_video_writer.cpp
  LIBS activemap_render opencv_imgproc opencv_imgcodecs)
target_include_directories(render_ar_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)

add_executable(ar_window_probe window_probe.cpp)
target_link_libraries(ar_window_probe PRIVATE activemap_render opencv_imgproc)
activemap_target_defaults(ar_window_probe)
activemap_add_test(render_ar_window_tests
  SOURCES test_window_viewer.cpp
  LIBS activemap_render)
target_compile_definitions(render_ar_window_tests PRIVATE WINDOW_PROBE="$<TARGET_FILE:ar_window_probe>")
add_dependencies(render_ar_window_tests ar_window_probe)

# activemap ar end to end on the default desk with a hand-written map (the red cup as a
# cylinder): a dropped tank hits the cup and ends on the desk, a fixed one stays, the
# video and contact sheet come out, bad input exits 2, --window runs under xvfb-run.
activemap_add_test(app_ar_tests
  SOURCES test_ar_command.cpp
  LIBS activemap_render activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_ar_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_ar_tests activemap)
