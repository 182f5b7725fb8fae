#version 300 es
// Fragment shader, GLSL ES 3.00 (WebGL2): diffuse lighting from two point lights, plus the
// picked-part tint. As diffuse-gl3.fshader, at high precision (GLSL ES has no default float
// precision in fragment shaders).
// inputs: vNormal, vPosition (eye space) | uniforms: uLight, uLight2 (eye space), uColor, uHighlight (0 or 1)
// outputs: fragColor, the lit colour
precision highp float;

uniform vec3 uLight;
uniform vec3 uLight2;
uniform vec3 uColor;
uniform float uHighlight;

in vec3 vNormal;
in vec3 vPosition;

out vec4 fragColor;

void main() {
  vec3 normal = normalize(vNormal);
  float diffuse = max(0.0, dot(normal, normalize(uLight - vPosition)));
  diffuse += max(0.0, dot(normal, normalize(uLight2 - vPosition)));
  vec3 intensity = uColor * diffuse;
  // The picked part is drawn brighter, pulled towards a warm white.
  intensity = mix(intensity, vec3(1.0, 1.0, 0.6), 0.4 * uHighlight);
  fragColor = vec4(intensity, 1.0);
}
