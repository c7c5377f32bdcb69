# activemap view (issue 20): the window-free parts (event scripts, key names, the
# letterbox, click -> surface point, the HUD's text and layout, the bitmap font), and the
# viewer end to end under xvfb-run: a scripted session drops a model at a clicked pixel
# (it rests within 1 cm of the surface point under it), a screenshot shows the HUD and the
# labels, pause holds the frame; bad input exits 2.
activemap_add_test(app_view_logic_tests
  SOURCES test_event_script.cpp test_letterbox.cpp test_surface_pick.cpp test_hud_layout.cpp test_view_frames.cpp
  LIBS activemap_view_logic activemap_slam opencv_core opencv_imgproc)
target_include_directories(app_view_logic_tests PRIVATE ${CMAKE_SOURCE_DIR}/app/view)
activemap_add_test(app_view_tests
  SOURCES test_view_cli.cpp
  LIBS activemap_hw activemap_slam nlohmann_json::nlohmann_json opencv_imgcodecs)
target_include_directories(app_view_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_view_tests activemap)
