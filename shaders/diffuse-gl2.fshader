// Fragment shader, GLSL 1.20: diffuse lighting from two point lights, plus the picked-part tint.
// inputs: vNormal, vPosition (eye space) | uniforms: uLight, uLight2 (eye space), uColor, uHighlight (0 or 1)
// outputs: the lit colour
#version 120

uniform vec3 uLight;
uniform vec3 uLight2;
uniform vec3 uColor;
uniform float uHighlight;

varying vec3 vNormal;
varying vec3 vPosition;

void main() {
  vec3 normal = normalize(vNormal);
  float diffuse = max(0.0, dot(normal, normalize(uLight - vPosition)));
  diffuse += max(0.0, dot(normal, normalize(uLight2 - vPosition)));
  vec3 intensity = uColor * diffuse;
  // The picked part is drawn brighter, pulled towards a warm white.
  intensity = mix(intensity, vec3(1.0, 1.0, 0.6), 0.4 * uHighlight);
  gl_FragColor = vec4(intensity, 1.0);
}
