#pragma once
// GLSL 3.30 core shaders of the offscreen renderer (embedded, so nothing is read at run time).
namespace activemap::render::shaders {

inline constexpr const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_colour;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view;
uniform mat4 u_projection;
out vec3 v_position_w;
out vec3 v_normal_w;
out vec2 v_uv;
out vec3 v_colour;
out float v_depth;
void main() {
  vec4 p_w = u_model * vec4(a_position, 1.0);
  vec4 p_e = u_view * p_w;
  v_position_w = p_w.xyz;
  v_normal_w = u_normal_matrix * a_normal;
  v_uv = a_uv;
  v_colour = a_colour;
  v_depth = -p_e.z;  // camera z (OpenCV) in metres
  gl_Position = u_projection * p_e;
}
)";

inline constexpr const char* kSceneFragment = R"(#version 330 core
in vec3 v_position_w;
in vec3 v_normal_w;
in vec2 v_uv;
in vec3 v_colour;
in float v_depth;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_id;
uniform sampler2D u_texture;
uniform int u_has_texture;
uniform vec3 u_colour;
uniform uint u_instance_id;
uniform float u_specular;
uniform vec3 u_eye_w;
uniform int u_light_count;
uniform vec3 u_light_direction[4];
uniform vec3 u_light_colour[4];
uniform float u_ambient;
void main() {
  vec3 albedo = u_colour * v_colour;
  if (u_has_texture != 0) albedo *= texture(u_texture, v_uv).rgb;
  vec3 n = normalize(v_normal_w);
  vec3 to_eye = normalize(u_eye_w - v_position_w);
  if (dot(n, to_eye) < 0.0) n = -n;  // two-sided lighting for open meshes
  vec3 c = u_ambient * albedo;
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l = -normalize(u_light_direction[i]);
    float diffuse = max(dot(n, l), 0.0);
    vec3 h = normalize(l + to_eye);
    float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 32.0) : 0.0;
    c += u_light_colour[i] * (diffuse * albedo + u_specular * spec);
  }
  o_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_depth = v_depth;
  o_id = u_instance_id;
}
)";

}  // namespace activemap::render::shaders
