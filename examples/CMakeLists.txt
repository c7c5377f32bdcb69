# examples/: small programs over the public headers of the libraries alone (built by CMake,
# run by `make test`).
add_executable(explore_default explore_default.cpp)
target_link_libraries(explore_default PRIVATE activemap_pipeline)
activemap_target_defaults(explore_default)
if(ACTIVEMAP_BUILD_TESTS)
  # Three NBV steps of the default desk from the source root (assets/ as a user has it): it
  # must exit 0 and print the map's score against the truth, at least 0.5 3D IoU.
  add_test(NAME Examples.ExploreDefault
           COMMAND sh -c "out=$($<TARGET_FILE:explore_default> assets/scenes/default.yaml 3) || exit 1; \
echo \"$out\" | tail -12; echo \"$out\" | grep -Eq 'against the truth: mean 3D IoU (0[.][5-9]|1[.]0)'"
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Examples.ExploreDefault PROPERTIES TIMEOUT 600)
endif()

# A contact sheet of scene files from one camera (docs/simulator.md, "Shipped scenes").
add_executable(scene_sheet scene_sheet.cpp)
target_link_libraries(scene_sheet PRIVATE activemap_hw activemap_render opencv_imgcodecs opencv_imgproc)
activemap_target_defaults(scene_sheet)
if(ACTIVEMAP_BUILD_TESTS)
  # Two household scenes into one sheet: it must exit 0 and write a PNG; a bad camera is bad input (2).
  add_test(NAME Examples.SceneSheet
           COMMAND sh -c "d=$(mktemp -d) && $<TARGET_FILE:scene_sheet> $d/s.png '-0.12 -0.42 0.78 0.42 0.0 0.04' \
assets/scenes/household/breakfast.yaml assets/scenes/household/coffee_break.yaml && \
head -c 8 $d/s.png | od -An -c | grep -q 'P   N   G' && \
{ $<TARGET_FILE:scene_sheet> $d/t.png '1 2 3' assets/scenes/household/breakfast.yaml; test $? -eq 2; } && \
test ! -e $d/t.png; r=$?; rm -rf $d; exit $r"
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
