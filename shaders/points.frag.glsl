#version 330 core
// Round point sprites: fragments outside the inscribed disc are discarded. A 1-pixel point is
// its pixel centre, so a sensor-view render at point size 1 reproduces the colour image.

flat in vec3 v_color;
uniform bool u_round;
out vec4 frag_color;

void main() {
  if (u_round) {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
  }
  frag_color = vec4(v_color, 1.0);
}
