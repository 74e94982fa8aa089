#version 330 core
// Surface: view-space position and normal, quad-frame coordinate for the wireframe, colour.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aCorner;
layout(location = 3) in vec4 aColor;
uniform mat4 uView;
uniform mat4 uProj;
out vec3 vViewPos;
out vec3 vViewNormal;
out vec2 vCorner;
out vec4 vColor;
void main() {
  vec4 vp = uView * vec4(aPos, 1.0);
  vViewPos = vp.xyz;
  vViewNormal = mat3(uView) * aNormal;
  vCorner = aCorner;
  vColor = aColor;
  gl_Position = uProj * vp;
}
