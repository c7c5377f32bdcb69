# pipeline: the sessions as a library (tracking, mapping, exploration, pick and place), each
# behind a small public API over interfaces (hw::FrameSource, hw::Arm, hw::DetectionSource,
# pipeline::PoseSource) and an options struct; truth enters only through
# pipeline::Evaluation. May use slam, render, physics and hw (docs/pipeline.md).
add_library(activemap_pipeline STATIC)
target_include_directories(activemap_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(activemap_pipeline
  PUBLIC activemap_hw activemap_slam activemap_render activemap_physics
  PUBLIC nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE spdlog::spdlog)
activemap_target_defaults(activemap_pipeline)

# Each part folder with a sources.cmake (sessions/, sources/, sim/, manipulation/, ...)
# adds its own sources to activemap_pipeline.
file(GLOB ACTIVEMAP_PIPELINE_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/sources.cmake)
foreach(part ${ACTIVEMAP_PIPELINE_PARTS})
  include(${part})
endforeach()
