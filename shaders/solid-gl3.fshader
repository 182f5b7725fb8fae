// Fragment shader, GLSL 1.50: the unlit solid colour ('f' toggles to it), plus the picked-part tint.
// uniforms: uColor, uHighlight (0 or 1) | outputs: fragColor
#version 150

uniform vec3 uColor;
uniform float uHighlight;

out vec4 fragColor;

void main() {
  fragColor = vec4(mix(uColor, vec3(1.0, 1.0, 0.6), 0.4 * uHighlight), 1.0);
}
