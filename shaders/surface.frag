#version 330 core
// Soft studio lighting (key, fill, hemisphere ambient, faint specular) and an anti-aliased quad wireframe.
in vec3 vViewPos;
in vec3 vViewNormal;
in vec2 vCorner;
in vec4 vColor;
uniform int uFlat;
uniform int uOrtho;
uniform int uWire;
uniform float uWireWidth;   // pixels
uniform vec4 uWireColor;    // straight alpha
out vec4 fragColor;

vec3 lighting(vec3 base, vec3 n, vec3 v) {
  vec3 key = normalize(vec3(-0.35, 0.55, 0.75));
  vec3 fill = normalize(vec3(0.6, -0.15, 0.55));
  float kd = max(dot(n, key), 0.0);
  float fd = max(dot(n, fill), 0.0);
  vec3 sky = vec3(1.0, 1.0, 1.02), ground = vec3(0.78, 0.76, 0.74);
  vec3 ambient = mix(ground, sky, 0.5 + 0.5 * n.y);
  vec3 h = normalize(key + v);
  float spec = pow(max(dot(n, h), 0.0), 48.0);
  vec3 c = base * (0.34 * ambient + 0.62 * kd + 0.16 * fd) + vec3(0.10 * spec);
  return c;
}

void main() {
  if (vColor.a == 0.0) discard; // a face replaced by surface pieces
  vec3 n = uFlat == 1 ? normalize(cross(dFdx(vViewPos), dFdy(vViewPos))) : normalize(vViewNormal);
  vec3 v = uOrtho == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vViewPos);
  if (dot(n, v) < 0.0) n = -n; // two-sided
  vec3 c = lighting(vColor.rgb, n, v);
  if (uWire == 1) {
    vec2 d = min(vCorner, 1.0 - vCorner);
    vec2 fw = max(fwidth(vCorner), vec2(1e-6));
    vec2 px = d / fw;
    float e = min(px.x, px.y);
    float w = 0.5 * uWireWidth;
    float a = 1.0 - smoothstep(w - 0.5, w + 0.5, e);
    // Fade the wireframe out where quads shrink to a few wire widths (dense meshes, far away): no grey mush.
    float quadPx = 1.0 / max(fw.x, fw.y);
    a *= clamp((quadPx / max(uWireWidth, 0.5) - 5.0) / 7.0, 0.0, 1.0);
    c = mix(c, uWireColor.rgb, a * uWireColor.a);
  }
  float alpha = vColor.a;
  fragColor = vec4(c * alpha, alpha); // premultiplied
}
