# The sessions' options as data: run.json's "config" and the --config files.
target_sources(activemap_pipeline PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/options_io.cpp
)
