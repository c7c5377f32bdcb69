#pragma once
// The uniforms the scene shaders share (shaders.hpp, ar_shaders.hpp), set from GLM: the
// camera (u_view, u_projection, u_eye_w), a model (u_model, u_normal_matrix) and the lights
// (u_light_count, u_light_direction[i], u_light_colour[i], u_ambient). Eigen values from
// render/'s public structs enter through glm_eigen.hpp here. Uniforms a shader does not use
// (location -1) are ignored by GL.
#include <Eigen/Core>
#include <vector>

#include "activemap/render/offscreen_renderer.hpp"
#include "gl_program.hpp"

namespace activemap::render {

// u_view, u_projection and u_eye_w (camera centre, world frame) of the program in use.
void set_camera_uniforms(const GlProgram& p, const RenderCamera& cam);
// u_model and u_normal_matrix (inverse transpose of the upper 3x3) of the program in use.
void set_model_uniforms(const GlProgram& p, const Eigen::Matrix4f& T_world_model);
// u_light_count, u_light_direction[i], u_light_colour[i] (= colour * intensity), u_ambient.
void set_light_uniforms(const GlProgram& p, const std::vector<DirectionalLight>& lights,
                        float ambient);

}  // namespace activemap::render
