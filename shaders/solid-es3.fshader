#version 300 es
// Fragment shader, GLSL ES 3.00 (WebGL2): the unlit solid colour ('f' toggles to it), plus the
// picked-part tint. As solid-gl3.fshader.
// uniforms: uColor, uHighlight (0 or 1) | outputs: fragColor
precision highp float;

uniform vec3 uColor;
uniform float uHighlight;

out vec4 fragColor;

void main() {
  fragColor = vec4(mix(uColor, vec3(1.0, 1.0, 0.6), 0.4 * uHighlight), 1.0);
}
