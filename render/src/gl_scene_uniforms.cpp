#include "gl_scene_uniforms.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <string>

#include "activemap/render/glm_eigen.hpp"
#include "activemap/render/projection.hpp"

namespace activemap::render {

void set_camera_uniforms(const GlProgram& p, const RenderCamera& cam) {
  // Built in double, handed to GL as float (GL 3.3 has no double uniforms for these).
  const glm::mat4 view(gl_eye_from_world(cam.T_world_camera));
  const glm::mat4 proj(gl_clip_from_eye(cam.K, cam.near_m, cam.far_m));
  glUniformMatrix4fv(p.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(p.uniform("u_projection"), 1, GL_FALSE, glm::value_ptr(proj));
  const glm::vec3 eye_w(to_glm(Eigen::Vector3d(cam.T_world_camera.translation())));
  glUniform3fv(p.uniform("u_eye_w"), 1, glm::value_ptr(eye_w));
}

void set_model_uniforms(const GlProgram& p, const Eigen::Matrix4f& T_world_model) {
  const glm::mat4 model = to_glm(T_world_model);
  // transpose(inverse()), not glm::inverseTranspose: like Eigen's 3x3 inverse it multiplies the
  // cofactors by 1/det (inverseTranspose divides by det), so the rendered images stay
  // byte-identical to the Eigen-built normal matrix's (inverseTranspose changed 2 pixels by 1).
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
  glUniformMatrix4fv(p.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model));
  glUniformMatrix3fv(p.uniform("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normal_matrix));
}

void set_light_uniforms(const GlProgram& p, const std::vector<DirectionalLight>& lights,
                        float ambient) {
  glUniform1i(p.uniform("u_light_count"), static_cast<GLint>(lights.size()));
  for (size_t i = 0; i < lights.size(); ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    const glm::vec3 direction = to_glm(lights[i].direction);
    const glm::vec3 colour = to_glm(lights[i].colour) * lights[i].intensity;
    glUniform3fv(p.uniform(("u_light_direction" + idx).c_str()), 1, glm::value_ptr(direction));
    glUniform3fv(p.uniform(("u_light_colour" + idx).c_str()), 1, glm::value_ptr(colour));
  }
  glUniform1f(p.uniform("u_ambient"), ambient);
}

}  // namespace activemap::render
