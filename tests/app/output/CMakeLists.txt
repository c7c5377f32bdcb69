# Whole output sets and the option checks (issue 19): app/output_folder.cpp and
# app/cli_checks.cpp compiled into the test (stage, swap, merge, stale stages, signals), the
# binary on re-runs, ar --out FOLDER and a scene without arm:, and the command line under fire:
# a run killed at seeded moments leaves the old or the new set
# (tests/integration/output_set_kill.sh), and the hostile-input run
# (tests/integration/hostile_inputs.sh).
activemap_add_test(app_output_tests
  SOURCES test_output_folder.cpp test_cli_checks.cpp test_output_cli.cpp
          ${CMAKE_SOURCE_DIR}/app/output_folder.cpp ${CMAKE_SOURCE_DIR}/app/cli_checks.cpp
          ${CMAKE_SOURCE_DIR}/app/run_info.cpp
  LIBS activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_output_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/app)
target_compile_definitions(app_output_tests PRIVATE ACTIVEMAP_GIT_REVISION="test")
add_dependencies(app_output_tests activemap)

add_test(NAME app_output_kill_test
         COMMAND ${CMAKE_SOURCE_DIR}/tests/integration/output_set_kill.sh $<TARGET_FILE:activemap> 19
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(app_output_kill_test PROPERTIES TIMEOUT 300)
add_test(NAME app_hostile_inputs
         COMMAND ${CMAKE_SOURCE_DIR}/tests/integration/hostile_inputs.sh $<TARGET_FILE:activemap>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(app_hostile_inputs PROPERTIES TIMEOUT 600)
