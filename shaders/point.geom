#version 330 core
// Expands a point into a screen-space square holding a disc of radius uRadius pixels.
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 gColor[];
uniform vec2 uViewport;
uniform float uRadius;
noperspective out vec2 fLocal;
flat out vec4 fColor;
void main() {
  vec4 p = gl_in[0].gl_Position;
  if (p.w <= 0.0) return;
  float r = uRadius + 1.0;
  vec2 px = 2.0 * r / uViewport * p.w;
  // Outputs are undefined after EmitVertex: every vertex writes all of them.
  vec4 c = gColor[0];
  fColor = c; fLocal = vec2(-r, -r); gl_Position = p + vec4(-px.x, -px.y, 0.0, 0.0); EmitVertex();
  fColor = c; fLocal = vec2(r, -r);  gl_Position = p + vec4(px.x, -px.y, 0.0, 0.0);  EmitVertex();
  fColor = c; fLocal = vec2(-r, r);  gl_Position = p + vec4(-px.x, px.y, 0.0, 0.0);  EmitVertex();
  fColor = c; fLocal = vec2(r, r);   gl_Position = p + vec4(px.x, px.y, 0.0, 0.0);   EmitVertex();
  EndPrimitive();
}
