// Vertex shader, GLSL 1.20 (compatibility profile): positions and normals to eye space.
// inputs: aPosition, aNormal (object space) | uniforms: uProjMatrix, uModelViewMatrix, uNormalMatrix
// outputs: vNormal, vPosition (eye space), gl_Position (clip space)
#version 120

uniform mat4 uProjMatrix;
uniform mat4 uModelViewMatrix;
uniform mat4 uNormalMatrix;

attribute vec3 aPosition;
attribute vec3 aNormal;

varying vec3 vNormal;
varying vec3 vPosition;

void main() {
  vNormal = vec3(uNormalMatrix * vec4(aNormal, 0.0));
  vec4 eyePosition = uModelViewMatrix * vec4(aPosition, 1.0);
  vPosition = vec3(eyePosition);
  gl_Position = uProjMatrix * eyePosition;
}
