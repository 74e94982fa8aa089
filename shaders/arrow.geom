#version 330 core
// Expands (tail, tip) into a screen-space shaft and a triangular head.
layout(lines) in;
layout(triangle_strip, max_vertices = 7) out;
in vec4 gColor[];
uniform vec2 uViewport;
uniform float uHalfWidth;
flat out vec4 fColor;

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
  if (len < 1e-3) return;
  vec2 dir = d / len;
  vec2 nrm = vec2(-dir.y, dir.x);
  float headLen = min(4.0 * uHalfWidth + 2.0, 0.6 * len);
  float headHalf = 2.6 * uHalfWidth + 1.0;
  vec2 sb = s1 - dir * headLen;
  vec4 pb = mix(p0, p1, 1.0 - headLen / len);
  // Outputs are undefined after EmitVertex: every vertex writes all of them.
  vec4 c = gColor[0];
  fColor = c; gl_Position = toClip(s0 - nrm * uHalfWidth, p0); EmitVertex();
  fColor = c; gl_Position = toClip(s0 + nrm * uHalfWidth, p0); EmitVertex();
  fColor = c; gl_Position = toClip(sb - nrm * uHalfWidth, pb); EmitVertex();
  fColor = c; gl_Position = toClip(sb + nrm * uHalfWidth, pb); EmitVertex();
  EndPrimitive();
  fColor = c; gl_Position = toClip(sb - nrm * headHalf, pb); EmitVertex();
  fColor = c; gl_Position = toClip(sb + nrm * headHalf, pb); EmitVertex();
  fColor = c; gl_Position = toClip(s1, p1); EmitVertex();
  EndPrimitive();
}
