#version 330 core
// Flat-shaded surfaces (grippers, overlay meshes) lit by a headlight: the face normal comes
// from screen-space derivatives, so meshes need no normals and every face reads as a solid side.

in vec3 v_world;
flat in vec3 v_color;
in float v_along;  // 0 at a gripper's palm, 1 at its finger tips
uniform vec3 u_eye;
out vec4 frag_color;

void main() {
  vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
  vec3 toEye = normalize(u_eye - v_world);
  float light = 0.35 + 0.65 * abs(dot(n, toEye));
  // The palm keeps the exact colour (a legend or a palette test reads it there); the tips are
  // 45 % darker, so fingers that point away from the eye read as receding.
  light *= 1.0 - 0.45 * v_along;
  frag_color = vec4(v_color * light, 1.0);
}
