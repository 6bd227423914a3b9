#version 330 core
// Flat-shaded surfaces (grippers, overlay meshes) lit by a headlight: the face normal comes
// from screen-space derivatives, so meshes need no normals and every face reads as a solid side.

in vec3 v_world;
flat in vec3 v_color;
uniform vec3 u_eye;
out vec4 frag_color;

void main() {
  vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
  vec3 toEye = normalize(u_eye - v_world);
  float light = 0.35 + 0.65 * abs(dot(n, toEye));
  frag_color = vec4(v_color * light, 1.0);
}
