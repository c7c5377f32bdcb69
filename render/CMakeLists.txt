# render: EGL offscreen OpenGL (surfaceless Mesa, no display), meshes, textures and the
# RGB / metric depth / instance-id passes. May use slam/geometry only.
add_library(activemap_render STATIC
  src/egl_context.cpp
  src/gl_program.cpp
  src/mesh_data.cpp
  src/gl_mesh.cpp
  src/gl_texture.cpp
  src/projection.cpp
  src/gl_scene_uniforms.cpp
  src/offscreen_renderer.cpp
  src/recycled_images.cpp
  src/gl_readback.cpp
  src/gltf_loader.cpp
  src/ar_compositor.cpp
  src/video_writer.cpp
  src/window_viewer.cpp
  src/interactive_window.cpp
)
# AR (issue 7): glTF models (Debian's libtinygltf.so holds the implementation), video
# files (OpenCV videoio with FFmpeg), the GLFW window viewer.
find_package(TinyGLTF REQUIRED)
# GL-side maths (projection, view, model, normal matrices; the uniforms) in GLM; Eigen poses
# enter through include/activemap/render/glm_eigen.hpp. Header-only and PRIVATE: the headers
# hw/, app/, physics/ include take Eigen types only (projection.hpp and glm_eigen.hpp are for
# render/ and its tests, which link glm::glm themselves).
find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
target_include_directories(activemap_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(activemap_render
  PUBLIC activemap_slam Eigen3::Eigen opencv_core
  PRIVATE glm::glm OpenGL::OpenGL OpenGL::EGL opencv_imgproc opencv_imgcodecs opencv_videoio TinyGLTF::TinyGLTF glfw)
target_compile_definitions(activemap_render PRIVATE GL_GLEXT_PROTOTYPES)
activemap_target_defaults(activemap_render)
