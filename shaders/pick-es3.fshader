#version 300 es
// Fragment shader, GLSL ES 3.00 (WebGL2), for the pick pass: writes the shape's ID colour exactly,
// unlit. As pick-gl3.fshader; high precision, so that k / 255 lands on k in an 8-bit channel.
// uniforms: uIdColor (each channel k / (2^bits - 1), so it lands on an exact framebuffer value)
precision highp float;

uniform vec3 uIdColor;

out vec4 fragColor;

void main() {
  fragColor = vec4(uIdColor, 1.0);
}
