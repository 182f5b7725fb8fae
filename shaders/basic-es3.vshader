#version 300 es
// Vertex shader, GLSL ES 3.00 (WebGL2): positions and normals to eye space. As basic-gl3.vshader;
// #version must be the first line in GLSL ES.
// inputs: aPosition, aNormal (object space) | uniforms: uProjMatrix, uModelViewMatrix, uNormalMatrix
// outputs: vNormal, vPosition (eye space), gl_Position (clip space)
precision highp float;

uniform mat4 uProjMatrix;
uniform mat4 uModelViewMatrix;
uniform mat4 uNormalMatrix;

in vec3 aPosition;
in vec3 aNormal;

out vec3 vNormal;
out vec3 vPosition;

void main() {
  vNormal = vec3(uNormalMatrix * vec4(aNormal, 0.0));
  vec4 eyePosition = uModelViewMatrix * vec4(aPosition, 1.0);
  vPosition = vec3(eyePosition);
  gl_Position = uProjMatrix * eyePosition;
}
