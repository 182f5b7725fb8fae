// Fragment shader, GLSL 1.20: the unlit solid colour ('f' toggles to it), plus the picked-part tint.
// uniforms: uColor, uHighlight (0 or 1) | outputs: the colour
#version 120

uniform vec3 uColor;
uniform float uHighlight;

void main() {
  gl_FragColor = vec4(mix(uColor, vec3(1.0, 1.0, 0.6), 0.4 * uHighlight), 1.0);
}
