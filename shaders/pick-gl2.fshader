// Fragment shader, GLSL 1.20, for the pick pass: writes the shape's ID colour exactly, unlit.
// uniforms: uIdColor (each channel k / (2^bits - 1), so it lands on an exact framebuffer value)
#version 120

uniform vec3 uIdColor;

void main() {
  gl_FragColor = vec4(uIdColor, 1.0);
}
