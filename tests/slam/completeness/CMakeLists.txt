# slam/completeness (SPEC 3) and the NBV utility (SPEC 4): entropy, surface-grid updates on
# synthetic depth images, carry-over, cylinders, predict() against update(), utility,
# s(x), stop rule, volume history, bad input.
activemap_add_test(slam_completeness_tests
  SOURCES
    test_cell_entropy.cpp
    test_completeness_map.cpp
    test_completeness_cylinder.cpp
    test_completeness_predict.cpp
    test_completeness_bad_input.cpp
    test_view_utility.cpp
    test_object_strategy_leads.cpp
    test_desk_survey.cpp
  LIBS activemap_slam)
