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
