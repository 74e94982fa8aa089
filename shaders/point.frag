#version 330 core
// A small shaded sphere impostor with an anti-aliased rim.
noperspective in vec2 fLocal;
flat in vec4 fColor;
uniform float uRadius;
uniform float uOutline;
uniform vec4 uOutlineColor;
out vec4 fragColor;
void main() {
  float dist = length(fLocal);
  float coverage = clamp(uRadius + 0.5 - dist, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec2 q = fLocal / max(uRadius, 0.5);
  float z = sqrt(max(1.0 - dot(q, q), 0.0));
  vec3 n = vec3(q.x, q.y, z);
  vec3 key = normalize(vec3(-0.4, 0.5, 0.8));
  float diff = max(dot(n, key), 0.0);
  float spec = pow(max(dot(n, normalize(key + vec3(0.0, 0.0, 1.0))), 0.0), 32.0);
  vec3 c = fColor.rgb * (0.45 + 0.6 * diff) + vec3(0.25 * spec);
  if (uOutline > 0.0) {
    float rim = smoothstep(uRadius - uOutline - 0.5, uRadius - uOutline + 0.5, dist);
    c = mix(c, uOutlineColor.rgb, rim * uOutlineColor.a);
  }
  float a = coverage * fColor.a;
  fragColor = vec4(c * a, a);
}
