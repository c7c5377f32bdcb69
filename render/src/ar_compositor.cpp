#include "activemap/render/ar_compositor.hpp"

#include <GL/glcorearb.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "activemap/render/egl_context.hpp"
#include "activemap/render/recycled_images.hpp"
#include "activemap/render/render_error.hpp"
#include "ar_shaders.hpp"
#include "gl_mesh.hpp"
#include "gl_program.hpp"
#include "gl_readback.hpp"
#include "gl_scene_uniforms.hpp"
#include "gl_texture.hpp"
#include "shaders.hpp"

namespace activemap::render {

namespace {

constexpr int kCylinderSegments = 96;      // depth (occlusion) mesh
constexpr int kWireCylinderSegments = 20;  // wireframe mesh: a readable outline

// A unit square in the z = 0 plane, [-1, 1]^2, uv over [0, 1]^2, normal +z.
MeshData make_unit_quad() {
  MeshData q;
  q.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  q.normals.assign(4, Eigen::Vector3f::UnitZ());
  q.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.indices = {0, 1, 2, 0, 2, 3};
  return q;
}

// A texture updated every frame: the camera image (BGR8) or the sensor depth (R32F).
struct StreamTexture {
  GLuint id = 0;
  int width = 0, height = 0, type = -1;
  void release() {
    if (id) glDeleteTextures(1, &id);
    id = 0;
    width = height = 0;
    type = -1;
  }
  void upload(const cv::Mat& image) {
    cv::Mat img = image.isContinuous() ? image : image.clone();
    if (id == 0) glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const bool depth = img.type() == CV_32FC1;
    const GLenum format = depth ? GL_RED : GL_BGR;
    const GLenum pixel = depth ? GL_FLOAT : GL_UNSIGNED_BYTE;
    if (img.cols != width || img.rows != height || img.type() != type) {
      glTexImage2D(GL_TEXTURE_2D, 0, depth ? GL_R32F : GL_RGB8, img.cols, img.rows, 0, format, pixel, img.data);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      width = img.cols;
      height = img.rows;
      type = img.type();
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, img.cols, img.rows, format, pixel, img.data);
    }
  }
};

struct ArFramebuffer {
  GLuint fbo = 0, colour = 0, mask = 0, depth = 0;
  int width = 0, height = 0;
  void release() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    GLuint rbs[3] = {colour, mask, depth};
    glDeleteRenderbuffers(3, rbs);
    *this = ArFramebuffer{};
  }
  void create(int w, int h) {
    release();
    width = w;
    height = h;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto rb = [&](GLenum format, GLenum attachment) {
      GLuint id = 0;
      glGenRenderbuffers(1, &id);
      glBindRenderbuffer(GL_RENDERBUFFER, id);
      glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, id);
      return id;
    };
    colour = rb(GL_RGBA8, GL_COLOR_ATTACHMENT0);
    mask = rb(GL_R8, GL_COLOR_ATTACHMENT1);
    depth = rb(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("AR framebuffer incomplete");
  }
};

struct UploadedPrimitive {
  std::unique_ptr<GlMesh> mesh;
  int texture = -1;  // into UploadedModel::textures
  Eigen::Vector4f base_colour{1, 1, 1, 1};
};
// (Held by unique_ptr: Eigen members make the structs' moves not noexcept, and vectors of
// move-only structs would then not compile.)

struct UploadedModel {
  std::vector<std::unique_ptr<UploadedPrimitive>> primitives;
  std::vector<std::unique_ptr<GlTexture>> textures;
  Eigen::AlignedBox3f bounds;
};

struct UploadedSolid {
  std::unique_ptr<GlMesh> mesh, wire;
  Eigen::Matrix4f T_world_solid;
};

}  // namespace

struct ArCompositor::Impl {
  EglContext context;
  std::unique_ptr<GlProgram> background, sensor_depth, flat, model, shadow;
  std::unique_ptr<GlMesh> quad;
  GLuint empty_vao = 0;
  StreamTexture image_texture, depth_texture;
  std::vector<std::unique_ptr<UploadedModel>> models;
  std::vector<std::unique_ptr<UploadedSolid>> solids;
  std::vector<std::unique_ptr<GlMesh>> occluder_meshes;
  std::vector<ArOccluder> occluders;
  std::vector<DirectionalLight> lights{{Eigen::Vector3f(0.3f, 0.2f, -1.0f), Eigen::Vector3f(1, 1, 1), 0.6f}};
  float ambient = 0.4f;
  ArFramebuffer fb;
  bool pack_invert = false;

  ~Impl() {
    try {
      context.make_current();
    } catch (...) {
      return;
    }
    models.clear();
    solids.clear();
    occluder_meshes.clear();
    quad.reset();
    background.reset();
    sensor_depth.reset();
    flat.reset();
    model.reset();
    shadow.reset();
    image_texture.release();
    depth_texture.release();
    if (empty_vao) glDeleteVertexArrays(1, &empty_vao);
    fb.release();
  }

  // The occluders into the depth buffer (the caller has masked colour off).
  void draw_occluders(const RenderCamera& cam) const {
    if (occluders.empty()) return;
    flat->use();
    set_camera_uniforms(*flat, cam);
    for (const ArOccluder& o : occluders) {
      set_model_uniforms(*flat, o.T_world_mesh);
      occluder_meshes[static_cast<size_t>(o.mesh)]->draw();
    }
  }

  void draw_fullscreen() const {
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }
};

ArCompositor::ArCompositor() : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.background = std::make_unique<GlProgram>(ar_shaders::kFullscreenVertex, ar_shaders::kBackgroundFragment);
  s.sensor_depth = std::make_unique<GlProgram>(ar_shaders::kFullscreenVertex, ar_shaders::kSensorDepthFragment);
  s.flat = std::make_unique<GlProgram>(shaders::kSceneVertex, ar_shaders::kFlatFragment);
  s.model = std::make_unique<GlProgram>(shaders::kSceneVertex, ar_shaders::kModelFragment);
  s.shadow = std::make_unique<GlProgram>(shaders::kSceneVertex, ar_shaders::kShadowFragment);
  s.quad = std::make_unique<GlMesh>(make_unit_quad());
  glGenVertexArrays(1, &s.empty_vao);
  s.pack_invert = gl_has_pack_invert();
}

ArCompositor::~ArCompositor() = default;

std::string ArCompositor::renderer_name() const { return impl_->context.renderer_name(); }

int ArCompositor::add_model(const GltfModel& model) {
  if (model.primitives.empty()) throw RenderError("AR model " + model.file.string() + " has no primitives");
  impl_->context.make_current();
  auto up = std::make_unique<UploadedModel>();
  for (const cv::Mat& t : model.textures) up->textures.push_back(std::make_unique<GlTexture>(t));
  for (const GltfPrimitive& p : model.primitives) {
    if (p.texture >= static_cast<int>(up->textures.size()))
      throw RenderError(p.name + " names texture " + std::to_string(p.texture) + ", which does not exist");
    auto prim = std::make_unique<UploadedPrimitive>();
    prim->mesh = std::make_unique<GlMesh>(p.mesh);
    prim->texture = p.texture;
    prim->base_colour = p.base_colour;
    up->primitives.push_back(std::move(prim));
  }
  up->bounds = model.bounds;
  impl_->models.push_back(std::move(up));
  return static_cast<int>(impl_->models.size()) - 1;
}

void ArCompositor::set_solids(const std::vector<ArSolid>& solids) {
  for (const ArSolid& s : solids)
    if (!s.half_extents.allFinite() || (s.half_extents.array() <= 0.0).any() || !s.T_world_solid.matrix().allFinite())
      throw RenderError("AR solid with non-finite pose or half extents <= 0");
  impl_->context.make_current();
  impl_->solids.clear();
  for (const ArSolid& s : solids) {
    MeshData m = s.kind == ArSolid::Kind::cuboid
                     ? make_cuboid(s.half_extents, 0.0)
                     : make_cylinder(s.half_extents.x(), s.half_extents.z(), kCylinderSegments, 0.0);
    auto up = std::make_unique<UploadedSolid>();
    up->mesh = std::make_unique<GlMesh>(m);
    up->wire = s.kind == ArSolid::Kind::cuboid
                   ? nullptr
                   : std::make_unique<GlMesh>(make_cylinder(s.half_extents.x(), s.half_extents.z(),
                                                            kWireCylinderSegments, 0.0));
    up->T_world_solid = s.T_world_solid.matrix().cast<float>();
    impl_->solids.push_back(std::move(up));
  }
}

int ArCompositor::add_occluder_mesh(const MeshData& mesh) {
  if (!mesh.valid()) throw RenderError("AR occluder mesh is invalid (sizes disagree, an index out of range or no triangle)");
  for (const Eigen::Vector3f& p : mesh.positions)
    if (!p.allFinite()) throw RenderError("AR occluder mesh has a non-finite vertex");
  impl_->context.make_current();
  impl_->occluder_meshes.push_back(std::make_unique<GlMesh>(mesh));
  return static_cast<int>(impl_->occluder_meshes.size()) - 1;
}

void ArCompositor::set_occluders(std::vector<ArOccluder> occluders) {
  const int n = static_cast<int>(impl_->occluder_meshes.size());
  for (const ArOccluder& o : occluders) {
    if (o.mesh < 0 || o.mesh >= n)
      throw RenderError("AR occluder names mesh " + std::to_string(o.mesh) + ", which does not exist (" +
                        std::to_string(n) + " occluder meshes)");
    if (!o.T_world_mesh.allFinite()) throw RenderError("AR occluder with a non-finite pose");
  }
  impl_->occluders = std::move(occluders);
}

void ArCompositor::set_desk_plane(const Eigen::Vector3d& normal, double d) {
  const double n = normal.norm();
  if (!normal.allFinite() || !std::isfinite(d) || !(n > 1e-9))
    throw RenderError("AR desk plane with a zero or non-finite normal");
  const Eigen::Vector3d up = normal / n;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up).toRotationMatrix();
  T.block<3, 1>(0, 3) = -(d / n) * up;
  T_world_desk_ = T.cast<float>();
}

void ArCompositor::set_lights(std::vector<DirectionalLight> lights, float ambient) {
  if (lights.size() > 4) lights.resize(4);
  impl_->lights = std::move(lights);
  impl_->ambient = ambient;
}

ArFrame ArCompositor::compose(const RenderCamera& cam, const cv::Mat& camera_bgr,
                              const std::vector<ArInstance>& instances, const ArOptions& o,
                              const cv::Mat& sensor_depth) {
  const int W = cam.K.width, H = cam.K.height;
  if (W <= 0 || H <= 0 || W > 8192 || H > 8192)
    throw RenderError("bad image size " + std::to_string(W) + "x" + std::to_string(H));
  if (!(cam.near_m > 0.0) || !(cam.far_m > cam.near_m)) throw RenderError("bad clip planes: need 0 < near < far");
  if (camera_bgr.type() != CV_8UC3 || camera_bgr.cols != W || camera_bgr.rows != H)
    throw RenderError("AR background must be a " + std::to_string(W) + "x" + std::to_string(H) +
                      " 8-bit BGR image (the camera's size)");
  if (o.occlusion == ArOcclusion::sensor_depth &&
      (sensor_depth.type() != CV_32FC1 || sensor_depth.cols != W || sensor_depth.rows != H))
    throw RenderError("AR sensor-depth occlusion needs a " + std::to_string(W) + "x" + std::to_string(H) +
                      " float depth image in metres");
  Impl& s = *impl_;
  for (const ArInstance& in : instances)
    if (in.model < 0 || in.model >= static_cast<int>(s.models.size()))
      throw RenderError("AR instance names model " + std::to_string(in.model) + ", which does not exist");

  s.context.make_current();
  if (s.fb.width != W || s.fb.height != H) s.fb.create(W, H);
  glBindFramebuffer(GL_FRAMEBUFFER, s.fb.fbo);
  const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, bufs);
  glViewport(0, 0, W, H);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const float zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, zero);
  const float far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);

  // 1. The camera image, no depth.
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  s.image_texture.upload(camera_bgr);
  s.background->use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.image_texture.id);
  glUniform1i(s.background->uniform("u_image"), 0);
  s.draw_fullscreen();

  // 2. The real objects into the depth buffer only.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  if (o.occlusion == ArOcclusion::map_solids) {
    s.flat->use();
    set_camera_uniforms(*s.flat, cam);
    for (const auto& solid : s.solids) {
      set_model_uniforms(*s.flat, solid->T_world_solid);
      solid->mesh->draw();
    }
    s.draw_occluders(cam);
  } else if (o.occlusion == ArOcclusion::sensor_depth) {
    glDepthFunc(GL_ALWAYS);
    s.depth_texture.upload(sensor_depth);
    s.sensor_depth->use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s.depth_texture.id);
    glUniform1i(s.sensor_depth->uniform("u_depth"), 0);
    glUniform1f(s.sensor_depth->uniform("u_near"), static_cast<float>(cam.near_m));
    glUniform1f(s.sensor_depth->uniform("u_far"), static_cast<float>(cam.far_m));
    s.draw_fullscreen();
    glDepthFunc(GL_LESS);
    s.draw_occluders(cam);  // where nearer than the measured depth (or none measured)
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  // 3. Contact shadows on the desk (tested against the real objects, not written).
  if (o.contact_shadow) {
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    s.shadow->use();
    set_camera_uniforms(*s.shadow, cam);
    const Eigen::Matrix4f T_desk_world = T_world_desk_.inverse();
    for (const ArInstance& in : instances) {
      const Eigen::AlignedBox3f& b = s.models[static_cast<size_t>(in.model)]->bounds;
      Eigen::AlignedBox3f db;  // bounds of the model in the desk frame (z = height above the desk)
      for (int c = 0; c < 8; ++c)
        db.extend((T_desk_world * in.T_world_model *
                   b.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).homogeneous())
                      .head<3>());
      const float height = db.min().z();
      if (height < -0.5f * db.sizes().z()) continue;  // below the desk
      const float fade = std::clamp(1.0f - std::max(height, 0.0f) / std::max(o.shadow_fade_m, 1e-3f), 0.0f, 1.0f);
      if (fade <= 0.0f) continue;
      const Eigen::Vector2f half = 0.5f * db.sizes().head<2>() * 1.6f;
      Eigen::Matrix4f T = Eigen::Matrix4f::Identity();  // desk frame <- unit quad
      T(0, 0) = half.x();
      T(1, 1) = half.y();
      T.block<3, 1>(0, 3) = Eigen::Vector3f(db.center().x(), db.center().y(), 0.0005f);
      set_model_uniforms(*s.shadow, T_world_desk_ * T);
      glUniform1f(s.shadow->uniform("u_strength"), o.shadow_strength * fade);
      s.quad->draw();
    }
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }

  // 4. The virtual models, lit.
  const GlProgram& p = *s.model;
  p.use();
  set_camera_uniforms(p, cam);
  set_light_uniforms(p, s.lights, s.ambient);
  glUniform1f(p.uniform("u_specular"), 0.2f);
  glUniform1i(p.uniform("u_texture"), 0);
  for (const ArInstance& in : instances) {
    const UploadedModel& m = *s.models[static_cast<size_t>(in.model)];
    set_model_uniforms(p, in.T_world_model);
    for (const auto& prim : m.primitives) {
      glUniform4fv(p.uniform("u_base_colour"), 1, prim->base_colour.data());
      glUniform1i(p.uniform("u_has_texture"), prim->texture >= 0 ? 1 : 0);
      if (prim->texture >= 0) m.textures[static_cast<size_t>(prim->texture)]->bind(GL_TEXTURE0);
      prim->mesh->draw();
    }
  }

  // 5. The map's wireframe on top (depth-tested against the models).
  if (o.wireframe && !s.solids.empty()) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDepthFunc(GL_LEQUAL);
    glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    s.flat->use();
    set_camera_uniforms(*s.flat, cam);
    glUniform3fv(s.flat->uniform("u_colour"), 1, o.wireframe_colour.data());
    for (const auto& solid : s.solids) {
      set_model_uniforms(*s.flat, solid->T_world_solid);
      (solid->wire ? solid->wire : solid->mesh)->draw();
    }
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDepthFunc(GL_LESS);
  }

  // Straight into the frame's images (recycled buffers, top row first), the mask
  // thresholded in place.
  ArFrame out;
  out.bgr = recycled_image(H, W, CV_8UC3);
  out.virtual_mask = recycled_image(H, W, CV_8UC1);
  read_attachment_top_first(GL_COLOR_ATTACHMENT0, GL_BGR, GL_UNSIGNED_BYTE, s.pack_invert, &out.bgr);
  read_attachment_top_first(GL_COLOR_ATTACHMENT1, GL_RED, GL_UNSIGNED_BYTE, s.pack_invert, &out.virtual_mask);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw RenderError("OpenGL error " + std::to_string(err) + " while compositing");
  cv::threshold(out.virtual_mask, out.virtual_mask, 127, 255, cv::THRESH_BINARY);
  return out;
}

}  // namespace activemap::render
