# slam/nbv: next-best view (SPEC 4-5): the view utility and volume history, the
# exploration strategies. (init_views.cpp is listed in slam/CMakeLists.txt.)
# Each part adds its own target_sources block below.

# The exploration strategies (strategy.hpp): the factory and one file per strategy.
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/strategy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/init_strategy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/random_strategy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coverage_strategy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_strategy.cpp)
# The object-driven utility f (SPEC 4): VolumeHistory (p_V), score_view, s(x), stop rule.
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/view_utility.cpp
  ${CMAKE_CURRENT_LIST_DIR}/volume_history.cpp
)
# Leads (beyond the paper): whether a view takes in a cut-off detection's box.
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/lead_view.cpp
)
# The desk survey (beyond the paper): where an object not found yet may still hide.
target_sources(activemap_slam PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/desk_survey.cpp
)
