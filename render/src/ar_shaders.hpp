#pragma once
// GLSL 3.30 core shaders of the AR compositor. The solids, models and shadows use the
// scene vertex shader of shaders.hpp (same vertex layout as GlMesh).
namespace activemap::render::ar_shaders {

// A triangle that covers the viewport; v_uv is the image coordinate (0, 0) = top-left.
inline constexpr const char* kFullscreenVertex = R"(#version 330 core
out vec2 v_uv;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_uv = vec2(0.5 * (p.x + 1.0), 1.0 - 0.5 * (p.y + 1.0));
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline constexpr const char* kBackgroundFragment = R"(#version 330 core
in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_mask;
uniform sampler2D u_image;
void main() {
  o_colour = vec4(texture(u_image, v_uv).rgb, 1.0);
  o_mask = 0.0;
}
)";

// Metric depth (camera z, m) -> window depth of the perspective projection with the
// given clip planes; no measurement (0) is the far plane.
inline constexpr const char* kSensorDepthFragment = R"(#version 330 core
in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_mask;
uniform sampler2D u_depth;
uniform float u_near;
uniform float u_far;
void main() {
  float z = texture(u_depth, v_uv).r;
  if (!(z > 0.0)) {
    gl_FragDepth = 1.0;
  } else {
    float ndc = (u_far + u_near) / (u_far - u_near) - 2.0 * u_far * u_near / ((u_far - u_near) * z);
    gl_FragDepth = clamp(0.5 * ndc + 0.5, 0.0, 1.0);
  }
  o_colour = vec4(0.0);
  o_mask = 0.0;
}
)";

inline constexpr const char* kFlatFragment = R"(#version 330 core
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_mask;
uniform vec3 u_colour;
void main() {
  o_colour = vec4(u_colour, 1.0);
  o_mask = 0.0;
}
)";

inline constexpr const char* kModelFragment = R"(#version 330 core
in vec3 v_position_w;
in vec3 v_normal_w;
in vec2 v_uv;
in vec3 v_colour;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_mask;
uniform sampler2D u_texture;
uniform int u_has_texture;
uniform vec4 u_base_colour;
uniform float u_specular;
uniform vec3 u_eye_w;
uniform int u_light_count;
uniform vec3 u_light_direction[4];
uniform vec3 u_light_colour[4];
uniform float u_ambient;
void main() {
  vec3 albedo = u_base_colour.rgb * v_colour;
  if (u_has_texture != 0) albedo *= texture(u_texture, v_uv).rgb;
  vec3 n = normalize(v_normal_w);
  vec3 to_eye = normalize(u_eye_w - v_position_w);
  if (dot(n, to_eye) < 0.0) n = -n;
  vec3 c = u_ambient * albedo;
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l = -normalize(u_light_direction[i]);
    float diffuse = max(dot(n, l), 0.0);
    vec3 h = normalize(l + to_eye);
    float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 32.0) : 0.0;
    c += u_light_colour[i] * (diffuse * albedo + u_specular * spec);
  }
  o_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_mask = 1.0;
}
)";

// A soft elliptical blob: v_uv runs over [0, 1]^2 of the shadow quad.
inline constexpr const char* kShadowFragment = R"(#version 330 core
in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_mask;
uniform float u_strength;
void main() {
  float d = length(2.0 * v_uv - vec2(1.0));
  o_colour = vec4(0.0, 0.0, 0.0, u_strength * (1.0 - smoothstep(0.2, 1.0, d)));
  o_mask = 0.0;
}
)";

}  // namespace activemap::render::ar_shaders
