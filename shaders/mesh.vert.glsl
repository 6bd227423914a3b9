#version 330 core
// Overlay meshes (the best-view arrow of a landscape, ...): world positions, one colour.

layout(location = 0) in vec3 a_position;

uniform mat4 u_view_proj;
uniform vec3 u_color;

out vec3 v_world;
flat out vec3 v_color;
out float v_along;  // the shared shaded.frag's finger-tip cue: none on meshes

void main() {
  v_world = a_position;
  v_color = u_color;
  v_along = 0.0;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
