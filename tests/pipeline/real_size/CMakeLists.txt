# Real-size objects (issue 15): the cabinet scene mapped through the mapping session on the
# simulator (EGL on llvmpipe), ring path, ground-truth poses.
activemap_add_test(pipeline_real_size_tests
  SOURCES test_cabinet_map.cpp
  LIBS activemap_pipeline)
