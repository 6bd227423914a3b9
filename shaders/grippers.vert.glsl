#version 330 core
// Instanced grippers: one template (graspnetAPI's four boxes as an affine function of width
// and depth, engine/grasp/gripper.cpp) and one instance per grasp.

layout(location = 0) in vec3 a_base;
layout(location = 1) in vec3 a_per_width;
layout(location = 2) in vec3 a_per_depth;
layout(location = 3) in vec3 i_axis_x;        // rotation column 0: approach
layout(location = 4) in vec3 i_axis_y;        // rotation column 1: closing
layout(location = 5) in vec3 i_axis_z;        // rotation column 2: height
layout(location = 6) in vec3 i_translation;
layout(location = 7) in vec4 i_params;        // width, depth, colour value, flags (1 flagged, 2 inspected)

uniform mat4 u_view_proj;
uniform vec2 u_range;
uniform sampler2D u_colormap;
uniform vec3 u_flag_color;
uniform int u_categorical;  // 1: the colour value is a palette id (verdicts)
// While one grasp is inspected the others fade towards the background by u_dim (0: none), so
// the inspected gripper stands out in its own colour.
uniform float u_dim;
uniform vec3 u_dim_color;

out vec3 v_world;
flat out vec3 v_color;
// 0 at the palm, 1 at the finger tips: a gripper seen end-on (along its approach) would be a
// flat outline, so the fingers darken towards their tips and the eye reads which way it opens.
out float v_along;

const float kTableSize = 256.0;

void main() {
  vec3 local = a_base + i_params.x * a_per_width + i_params.y * a_per_depth;
  vec3 world = mat3(i_axis_x, i_axis_y, i_axis_z) * local + i_translation;
  v_world = world;
  // Only the fingers' tip corners move with depth, so a_per_depth.x is 1 there and 0 elsewhere.
  v_along = clamp(a_per_depth.x, 0.0, 1.0);
  gl_Position = u_view_proj * vec4(world, 1.0);
  float flags = floor(i_params.w + 0.5);
  bool inspected = flags >= 2.0;
  if (flags - 2.0 * floor(flags / 2.0) > 0.5) {
    v_color = u_flag_color;
  } else if (u_categorical == 1) {
    float id = floor(i_params.z + 0.5);
    id -= 256.0 * floor(id / 256.0);
    v_color = texelFetch(u_colormap, ivec2(int(id), 0), 0).rgb;
  } else {
    float span = u_range.y - u_range.x;
    float t = span > 0.0 ? clamp((i_params.z - u_range.x) / span, 0.0, 1.0) : 0.5;
    v_color = texture(u_colormap, vec2((t * (kTableSize - 1.0) + 0.5) / kTableSize, 0.5)).rgb;
  }
  if (!inspected && u_dim > 0.0) v_color = mix(v_color, u_dim_color, u_dim);
}
