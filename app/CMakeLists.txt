# app: the `activemap` binary. May use every room.
add_executable(activemap
  main.cpp
  cli.cpp
  scene_check_command.cpp
  render_command.cpp
  arm_command.cpp
  track_command.cpp
  tum_input.cpp
  live_input.cpp
  devices_command.cpp
  truth_input.cpp
  bag_input.cpp
  track_outputs.cpp
  number_list.cpp
  run_info.cpp
  scene_input.cpp
  output_folder.cpp
  cli_checks.cpp
  map_command.cpp
  map_outputs.cpp
  fit_clouds_command.cpp
  map_results.cpp
  scene_exploration.cpp
  pose_choice.cpp
  sim_input.cpp
  explore_outputs.cpp
  object_history_outputs.cpp
  line_plot.cpp
  bench_table1.cpp
  explore_command.cpp
  bench_command.cpp
  bench_table.cpp
  bench_shard.cpp
  grasp_command.cpp
  place_command.cpp
  map_for_manipulation.cpp
  place_video.cpp
  ar_model.cpp
  ar_command.cpp
  ar_recorded.cpp
  ar_table_point.cpp
  mission_video.cpp
  session_placements.cpp
  session_command.cpp
  detector_stats_command.cpp
  view/view_inputs.cpp
  view/view_command.cpp
)
# activemap view's window-free parts (event scripts, keys, letterbox, surface picking, the
# HUD's layout, text and drawing, the frames' first pass and loop), also linked by tests/app/view.
add_library(activemap_view_logic STATIC
  view/event_script.cpp view/view_keys.cpp view/letterbox.cpp view/surface_pick.cpp view/hud_layout.cpp
  view/hud_draw.cpp view/view_frames.cpp)
target_include_directories(activemap_view_logic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/view)
target_link_libraries(activemap_view_logic PUBLIC activemap_pipeline activemap_hw activemap_slam opencv_core
                                           PRIVATE opencv_imgproc spdlog::spdlog)
activemap_target_defaults(activemap_view_logic)

target_link_libraries(activemap PRIVATE activemap_view_logic activemap_pipeline activemap_hw activemap_render activemap_physics activemap_slam
                                        CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
                                        opencv_imgcodecs)
activemap_target_defaults(activemap)

# The git revision, recorded in every run.json.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE ACTIVEMAP_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ACTIVEMAP_GIT_REVISION)
  set(ACTIVEMAP_GIT_REVISION "unknown")
endif()
set_source_files_properties(run_info.cpp PROPERTIES COMPILE_DEFINITIONS
                            "ACTIVEMAP_GIT_REVISION=\"${ACTIVEMAP_GIT_REVISION}\"")
