# render: EGL offscreen OpenGL (surfaceless Mesa, no display), meshes, textures and the
# RGB / metric depth / instance-id passes. May use slam/geometry only.
add_library(activemap_render STATIC
  src/egl_context.cpp
  src/gl_program.cpp
  src/mesh_data.cpp
  src/gl_mesh.cpp
  src/gl_texture.cpp
  src/projection.cpp
  src/offscreen_renderer.cpp
)
target_include_directories(activemap_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(activemap_render
  PUBLIC activemap_slam Eigen3::Eigen opencv_core
  PRIVATE OpenGL::OpenGL OpenGL::EGL opencv_imgproc opencv_imgcodecs)
target_compile_definitions(activemap_render PRIVATE GL_GLEXT_PROTOTYPES)
activemap_target_defaults(activemap_render)
