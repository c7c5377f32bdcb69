find_package(glm REQUIRED)
activemap_add_test(test_render
  SOURCES test_projection.cpp test_glm_matrices.cpp test_mesh_data.cpp test_offscreen_renderer.cpp test_recycled_images.cpp
  LIBS activemap_render glm::glm)
