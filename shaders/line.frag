#version 330 core
// Anti-aliased capsule with an optional rim and a faint tube shading.
noperspective in vec2 fLocal;
noperspective in vec4 fColor;
flat in float fLength;
uniform float uHalfWidth;
uniform float uOutline;     // pixels
uniform vec4 uOutlineColor;
out vec4 fragColor;
void main() {
  float x = fLocal.x;
  float dx = x < 0.0 ? -x : (x > fLength ? x - fLength : 0.0);
  float dist = length(vec2(dx, fLocal.y));
  float coverage = clamp(uHalfWidth + 0.5 - dist, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec3 c = fColor.rgb;
  float t = clamp(dist / max(uHalfWidth, 0.5), 0.0, 1.0);
  c *= 1.0 - 0.18 * t * t;
  if (uOutline > 0.0) {
    float rim = smoothstep(uHalfWidth - uOutline - 0.5, uHalfWidth - uOutline + 0.5, dist);
    c = mix(c, uOutlineColor.rgb, rim * uOutlineColor.a);
  }
  float a = coverage * fColor.a;
  fragColor = vec4(c * a, a);
}
