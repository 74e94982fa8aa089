#version 330 core
// Expands a segment into a screen-space rectangle with round caps (the fragment shader cuts the capsule).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 gColor[];
uniform vec2 uViewport;     // pixels of the target
uniform float uHalfWidth;   // pixels
noperspective out vec2 fLocal; // (along from the start, across) in pixels
noperspective out vec4 fColor;
flat out float fLength;

vec4 toClip(vec2 s, vec4 ref) {
  vec2 ndc = s / uViewport * 2.0 - 1.0;
  return vec4(ndc * ref.w, ref.z, ref.w);
}

void main() {
  vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;
  vec2 s0 = (p0.xy / p0.w * 0.5 + 0.5) * uViewport;
  vec2 s1 = (p1.xy / p1.w * 0.5 + 0.5) * uViewport;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float r = uHalfWidth + 1.0;
  // Outputs are undefined after EmitVertex: every vertex writes all of them.
  fLength = len; fColor = gColor[0]; fLocal = vec2(-r, -r); gl_Position = toClip(s0 - dir * r - nrm * r, p0); EmitVertex();
  fLength = len; fColor = gColor[0]; fLocal = vec2(-r, r);  gl_Position = toClip(s0 - dir * r + nrm * r, p0); EmitVertex();
  fLength = len; fColor = gColor[1]; fLocal = vec2(len + r, -r); gl_Position = toClip(s1 + dir * r - nrm * r, p1); EmitVertex();
  fLength = len; fColor = gColor[1]; fLocal = vec2(len + r, r);  gl_Position = toClip(s1 + dir * r + nrm * r, p1); EmitVertex();
  EndPrimitive();
}
