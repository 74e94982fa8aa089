#version 330 core
// Lines, arrows and points: moved towards the eye by uDepthBias (world units) to stay over the surface.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec4 aColor;
uniform mat4 uView;
uniform mat4 uProj;
uniform float uDepthBias;
uniform int uOrtho;
out vec4 gColor;
void main() {
  vec4 vp = uView * vec4(aPos, 1.0);
  vec3 toEye = uOrtho == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vp.xyz);
  vp.xyz += toEye * uDepthBias;
  gColor = aColor;
  gl_Position = uProj * vp;
}
