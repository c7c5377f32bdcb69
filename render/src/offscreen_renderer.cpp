#include "activemap/render/offscreen_renderer.hpp"

#include <GL/glcorearb.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "activemap/render/egl_context.hpp"
#include "activemap/render/recycled_images.hpp"
#include "activemap/render/render_error.hpp"
#include "gl_mesh.hpp"
#include "gl_program.hpp"
#include "gl_readback.hpp"
#include "gl_scene_uniforms.hpp"
#include "gl_texture.hpp"
#include "shaders.hpp"

namespace activemap::render {

namespace {
// Colour, depth and id attachments of one size.
struct Framebuffer {
  GLuint fbo = 0, colour = 0, depth_value = 0, ids = 0, depth_stencil = 0;
  int width = 0, height = 0;

  void release() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    GLuint rbs[4] = {colour, depth_value, ids, depth_stencil};
    glDeleteRenderbuffers(4, rbs);
    *this = Framebuffer{};
  }

  void create(int w, int h) {
    release();
    width = w;
    height = h;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto make_rb = [&](GLenum format, GLenum attachment) {
      GLuint rb = 0;
      glGenRenderbuffers(1, &rb);
      glBindRenderbuffer(GL_RENDERBUFFER, rb);
      glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
      return rb;
    };
    colour = make_rb(GL_RGBA8, GL_COLOR_ATTACHMENT0);
    depth_value = make_rb(GL_R32F, GL_COLOR_ATTACHMENT1);
    ids = make_rb(GL_R16UI, GL_COLOR_ATTACHMENT2);  // instance ids are 16-bit
    depth_stencil = make_rb(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("framebuffer incomplete: status " + std::to_string(status));
  }
};
}  // namespace

struct OffscreenRenderer::Impl {
  EglContext context;
  std::unique_ptr<GlProgram> program;
  std::vector<std::unique_ptr<GlMesh>> meshes;
  std::vector<std::unique_ptr<GlTexture>> textures;
  std::vector<RenderItem> items;
  std::vector<DirectionalLight> lights;
  float ambient = 0.35f;
  Framebuffer fb;
  bool pack_invert = false;

  ~Impl() {
    try {
      context.make_current();
    } catch (...) {
      return;
    }
    meshes.clear();
    textures.clear();
    program.reset();
    fb.release();
  }
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) {
  impl_->program = std::make_unique<GlProgram>(shaders::kSceneVertex, shaders::kSceneFragment);
  impl_->pack_invert = gl_has_pack_invert();
}

OffscreenRenderer::~OffscreenRenderer() = default;

std::string OffscreenRenderer::renderer_name() const { return impl_->context.renderer_name(); }

int OffscreenRenderer::add_mesh(const MeshData& mesh) {
  impl_->context.make_current();
  impl_->meshes.push_back(std::make_unique<GlMesh>(mesh));
  return static_cast<int>(impl_->meshes.size()) - 1;
}

int OffscreenRenderer::add_texture(const cv::Mat& bgr8) {
  impl_->context.make_current();
  impl_->textures.push_back(std::make_unique<GlTexture>(bgr8));
  return static_cast<int>(impl_->textures.size()) - 1;
}

void OffscreenRenderer::set_items(std::vector<RenderItem> items) {
  for (const auto& it : items) {
    if (it.mesh < 0 || it.mesh >= static_cast<int>(impl_->meshes.size()))
      throw RenderError("render item names mesh " + std::to_string(it.mesh) + ", which does not exist");
    if (it.texture >= static_cast<int>(impl_->textures.size()))
      throw RenderError("render item names texture " + std::to_string(it.texture) +
                        ", which does not exist");
  }
  impl_->items = std::move(items);
}

void OffscreenRenderer::set_lights(std::vector<DirectionalLight> lights, float ambient) {
  if (lights.size() > 4) lights.resize(4);
  impl_->lights = std::move(lights);
  impl_->ambient = ambient;
}

RenderFrame OffscreenRenderer::render(const RenderCamera& cam) {
  const int W = cam.K.width, H = cam.K.height;
  if (W <= 0 || H <= 0 || W > 8192 || H > 8192)
    throw RenderError("bad image size " + std::to_string(W) + "x" + std::to_string(H));
  if (!(cam.near_m > 0.0) || !(cam.far_m > cam.near_m))
    throw RenderError("bad clip planes: need 0 < near < far");
  Impl& s = *impl_;
  s.context.make_current();
  if (s.fb.width != W || s.fb.height != H) s.fb.create(W, H);

  glBindFramebuffer(GL_FRAMEBUFFER, s.fb.fbo);
  const GLenum bufs[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, bufs);
  glViewport(0, 0, W, H);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const float bg[4] = {background_.x(), background_.y(), background_.z(), 1.0f};
  const float zero_f[4] = {0, 0, 0, 0};
  const GLuint zero_u[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, bg);
  glClearBufferfv(GL_COLOR, 1, zero_f);
  glClearBufferuiv(GL_COLOR, 2, zero_u);
  glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);

  const GlProgram& p = *s.program;
  p.use();
  set_camera_uniforms(p, cam);
  set_light_uniforms(p, s.lights, s.ambient);
  glUniform1i(p.uniform("u_texture"), 0);

  for (const RenderItem& it : s.items) {
    set_model_uniforms(p, it.T_world_model);
    glUniform3fv(p.uniform("u_colour"), 1, it.colour.data());
    glUniform1ui(p.uniform("u_instance_id"), it.instance_id);
    glUniform1f(p.uniform("u_specular"), it.specular);
    const bool textured = it.texture >= 0;
    glUniform1i(p.uniform("u_has_texture"), textured ? 1 : 0);
    if (textured) s.textures[static_cast<size_t>(it.texture)]->bind(GL_TEXTURE0);
    s.meshes[static_cast<size_t>(it.mesh)]->draw();
  }

  // One readback per image, straight into the frame's images (recycled buffers), in the
  // formats they have: BGR bytes, float metres, 16-bit ids.
  RenderFrame out;
  out.bgr = recycled_image(H, W, CV_8UC3);
  out.depth = recycled_image(H, W, CV_32FC1);
  out.ids = recycled_image(H, W, CV_16UC1);
  read_attachment_top_first(GL_COLOR_ATTACHMENT0, GL_BGR, GL_UNSIGNED_BYTE, s.pack_invert, &out.bgr);
  read_attachment_top_first(GL_COLOR_ATTACHMENT1, GL_RED, GL_FLOAT, s.pack_invert, &out.depth);
  read_attachment_top_first(GL_COLOR_ATTACHMENT2, GL_RED_INTEGER, GL_UNSIGNED_SHORT, s.pack_invert, &out.ids);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw RenderError("OpenGL error " + std::to_string(err) + " while rendering");
  // Depth beyond the far plane cannot occur (clipped); nothing hit stays 0.
  return out;
}

}  // namespace activemap::render
