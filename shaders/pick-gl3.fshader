// Fragment shader, GLSL 1.50, for the pick pass: writes the shape's ID colour exactly, unlit.
// uniforms: uIdColor (each channel k / (2^bits - 1), so it lands on an exact framebuffer value)
#version 150

uniform vec3 uIdColor;

out vec4 fragColor;

void main() {
  fragColor = vec4(uIdColor, 1.0);
}
