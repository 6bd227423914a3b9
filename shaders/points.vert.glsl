#version 330 core
// Point sprites: colour per point from RGB, a scalar through the colormap texture, a category
// id through the palette, or one uniform colour. Changing the colormap or range changes only
// uniforms; geometry is never re-uploaded for that.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;   // normalised unsigned bytes
layout(location = 2) in float a_scalar;
layout(location = 3) in float a_visible;  // 0 hides the point (background hidden, ...); 1 when unset

uniform mat4 u_view_proj;
uniform float u_point_size;
uniform int u_color_mode;  // 0 rgb, 1 scalar colormap, 2 uniform colour, 3 categorical
uniform vec2 u_range;      // min, max of the colormap
uniform sampler2D u_colormap;  // 256 x 1, linear filtering
uniform vec3 u_uniform_color;
uniform vec3 u_nan_color;
uniform float u_muted;  // 0 = as coloured; towards light grey (engine mutedColor, same formula)
uniform int u_zero_context;  // categorical: id 0 shows the point's RGB as grey (a_color bound)

flat out vec3 v_color;

const float kTableSize = 256.0;

void main() {
  gl_Position = u_view_proj * vec4(a_position, 1.0);
  gl_PointSize = u_point_size;
  if (a_visible < 0.5) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: the point is culled
    gl_PointSize = 0.0;
  }
  if (u_color_mode == 0) {
    v_color = a_color;
  } else if (u_color_mode == 2) {
    v_color = u_uniform_color;
  } else if (isnan(a_scalar) || isinf(a_scalar)) {
    v_color = u_nan_color;
  } else if (u_color_mode == 3) {
    float id = floor(a_scalar + 0.5);
    id -= 256.0 * floor(id / 256.0);  // wrap negatives too (GLSL's % is undefined for them)
    v_color = texelFetch(u_colormap, ivec2(int(id), 0), 0).rgb;
    if (u_zero_context == 1 && id == 0.0)
      v_color = vec3(0.15 + 0.6 * dot(a_color, vec3(0.299, 0.587, 0.114)));
  } else {
    float span = u_range.y - u_range.x;
    float t = span > 0.0 ? clamp((a_scalar - u_range.x) / span, 0.0, 1.0) : 0.5;
    // Centre of texel i is (i + 0.5) / 256: this maps t = 0 and t = 1 onto the end texels,
    // matching Colormap::sample on the CPU.
    v_color = texture(u_colormap, vec2((t * (kTableSize - 1.0) + 0.5) / kTableSize, 0.5)).rgb;
  }
  if (u_muted > 0.0) {
    float luma = dot(v_color, vec3(0.299, 0.587, 0.114));
    vec3 grey = mix(v_color, vec3(luma), u_muted);
    v_color = mix(grey, vec3(1.0), 0.45 * u_muted);
  }
}
